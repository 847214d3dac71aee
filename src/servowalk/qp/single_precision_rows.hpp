#pragma once

#include <Eigen/Core>
#include <algorithm>

#include "servowalk/qp/nonzero_span.hpp"
#include "servowalk/qp/padding.hpp"
#include "servowalk/qp/problem.hpp"
#include "servowalk/qp/simd_packet.hpp"

namespace servowalk::qp {

// Rows of a matrix in single precision, for products whose result only guides a choice: G&I's
// pick of the constraint to add, which the solver then checks in double. A row's span is half
// the bytes: the controller-shaped C (150 × 70) takes 54 KB in double, more than this machine's
// 48 KB L1 data cache, and 32 KB in single precision (docs/qp.md, session 17).
using SingleRowMajorMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Columns come in whole single packets and in whole double ones (padding.hpp).
inline constexpr int kSinglePaddedColumns = std::max(kPaddedRows, kSinglePacketSize);

[[nodiscard]] constexpr int singlePaddedSize(int n) {
  return (n + kSinglePaddedColumns - 1) / kSinglePaddedColumns * kSinglePaddedColumns;
}

// The span widened to whole single packets.
[[nodiscard]] constexpr NonzeroSpan singleSpan(NonzeroSpan span) {
  return {span.begin / kSinglePaddedColumns * kSinglePaddedColumns, singlePaddedSize(span.end)};
}

// F(i, j) = M(i, j) rounded to single precision for the `rows` rows from `first` and the
// columns j of singleSpan(span) below M's column count. F has singlePaddedSize(M.cols())
// columns, zero from M.cols() on; M is zero outside `span` on those rows, so that F is M's
// rounding on singleSpan(span).
void roundRows(const RowMajorMatrix& M, Eigen::Index first, Eigen::Index rows, NonzeroSpan span,
               SingleRowMajorMatrix& F);

// y(i) = F(first + i, s) x(s) for i < rows and s = singleSpan(span), summed in single precision;
// x has F's column count, its entries aligned like Eigen's allocations.
void multiplySingleRows(const SingleRowMajorMatrix& F, Eigen::Index first, Eigen::Index rows,
                        NonzeroSpan span, const float* x, float* y);

}  // namespace servowalk::qp
