#include "servowalk/qp/nonzero_span.hpp"

#include "servowalk/qp/padding.hpp"

namespace servowalk::qp {
namespace {

// Whether the kPaddedRows entries from v on are all zero.
bool isZeroPacket(const double* v) {
  return Eigen::Map<const Eigen::Matrix<double, kPaddedRows, 1>>(v).cwiseAbs().maxCoeff() == 0.0;
}

// Packet by packet from each end of v[0, size): a dense row costs two packets.
NonzeroSpan spanOf(const double* v, int size) {
  const int whole = size / kPaddedRows * kPaddedRows;
  const auto isNonzero = [&](int k) {
    if (k < whole) {
      return !isZeroPacket(v + k);
    }
    return Eigen::Map<const Eigen::VectorXd>(v + k, size - k).cwiseAbs().maxCoeff() != 0.0;
  };
  int end = paddedSize(size);
  while (end > 0 && !isNonzero(end - kPaddedRows)) {
    end -= kPaddedRows;
  }
  int begin = 0;
  while (begin < end && !isNonzero(begin)) {
    begin += kPaddedRows;
  }
  return {begin, end};
}

}  // namespace

NonzeroSpan alignedNonzeroSpan(const Eigen::Ref<const Eigen::RowVectorXd>& v) {
  return spanOf(v.data(), static_cast<int>(v.size()));
}

int nonzeroEnd(const Eigen::Ref<const Eigen::VectorXd>& v, int floor) {
  // Whole packets of zeros first (a row over a leading block has a long zero tail).
  auto end = static_cast<int>(v.size());
  while (end - kPaddedRows >= floor && isZeroPacket(v.data() + end - kPaddedRows)) {
    end -= kPaddedRows;
  }
  while (end > floor && v(end - 1) == 0.0) {
    --end;
  }
  return end;
}

}  // namespace servowalk::qp
