#include "servowalk/qp/row_scan.hpp"

#include <algorithm>
#include <array>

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

// The packets of Eigen's intrinsics, for the bitwise or.
using SimdPacket = Eigen::internal::packet_traits<double>::type;
constexpr int kSimdSize = Eigen::internal::packet_traits<double>::size;

// Copies v[0, size) to `to` (when not null) and returns the bits of every 0·v or-ed together:
// those of ±0 while every v is finite (0·v is NaN for ±∞ and NaN), with no chain of
// additions whose latency each packet would wait on. Kept in a local, the bits stay in a
// register: stores through `to` may alias a packet held by reference.
SimdPacket copyAndCheck(const double* v, int size, double* to) {
  namespace internal = Eigen::internal;
  const SimdPacket zero = internal::pset1<SimdPacket>(0.0);
  SimdPacket bits = zero;
  int k = 0;
  for (; k + kSimdSize <= size; k += kSimdSize) {
    const SimdPacket p = internal::ploadu<SimdPacket>(v + k);
    bits = internal::por(bits, internal::pmul(p, zero));
    if (to != nullptr) {
      internal::pstoreu(to + k, p);
    }
  }
  double tail = 0.0;
  for (; k < size; ++k) {
    tail += v[k] * 0.0;
    if (to != nullptr) {
      to[k] = v[k];
    }
  }
  return internal::por(bits, internal::pset1<SimdPacket>(tail));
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

RowScan scanRows(const RowMajorMatrix& M, RowMajorMatrix* padded,
                 Eigen::Ref<Eigen::VectorXd> squared_norm, std::vector<NonzeroSpan>& spans) {
  const auto columns = static_cast<int>(M.cols());
  const int padded_columns = padded != nullptr ? static_cast<int>(padded->cols()) : columns;
  RowScan scan;
  SimdPacket bits = Eigen::internal::pset1<SimdPacket>(0.0);
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    const double* source = M.data() + i * columns;
    double* target = padded != nullptr ? padded->data() + i * padded_columns : nullptr;
    bits = Eigen::internal::por(bits, copyAndCheck(source, columns, target));
    const double* row = target != nullptr ? target : source;
    NonzeroSpan& span = spans[i];
    if (!isZero(row, 0, span.begin) || !isZero(row, span.end, padded_columns)) {
      span = alignedNonzeroSpan(M.row(i));
      scan.spans_changed = true;
    }
    squared_norm(i) = squaredNorm(row, span);
  }
  std::array<double, kSimdSize> lanes{};
  Eigen::internal::pstoreu(lanes.data(), bits);
  scan.finite = std::all_of(lanes.begin(), lanes.end(), [](double lane) { return lane == 0.0; });
  return scan;
}

}  // namespace servowalk::qp
