#include "servowalk/qp/row_scan.hpp"

#include "servowalk/qp/padding.hpp"

namespace servowalk::qp {
namespace {

using Packet = Eigen::Matrix<double, kPaddedRows, 1>;

Packet packetAt(const double* v) {
  return Eigen::Map<const Packet>(v);
}

// Whether v[begin, end) (whole packets) is all zero: the largest |entry| of each lane, one
// reduction at the end.
bool isZero(const double* v, int begin, int end) {
  Packet largest = Packet::Zero();
  for (int k = begin; k < end; k += kPaddedRows) {
    largest = largest.cwiseMax(packetAt(v + k).cwiseAbs());
  }
  return largest.maxCoeff() == 0.0;
}

double squaredNorm(const double* v, NonzeroSpan span) {
  Packet sum = Packet::Zero();
  for (int k = span.begin; k < span.end; k += kPaddedRows) {
    const Packet p = packetAt(v + k);
    sum += p.cwiseProduct(p);
  }
  return sum.sum();
}

}  // namespace

bool scanRows(const RowMajorMatrix& M, Eigen::Ref<Eigen::VectorXd> squared_norm,
              std::vector<NonzeroSpan>& spans) {
  const auto columns = static_cast<int>(M.cols());
  bool changed = false;
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    const double* row = M.data() + i * columns;
    NonzeroSpan& span = spans[i];
    if (!isZero(row, 0, span.begin) || !isZero(row, span.end, columns)) {
      span = alignedNonzeroSpan(M.row(i));
      changed = true;
    }
    squared_norm(i) = squaredNorm(row, span);
  }
  return changed;
}

}  // namespace servowalk::qp
