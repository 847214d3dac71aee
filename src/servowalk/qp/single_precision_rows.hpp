#pragma once

#include <Eigen/Core>

#include "servowalk/qp/nonzero_span.hpp"
#include "servowalk/qp/padding.hpp"
#include "servowalk/qp/problem.hpp"
#include "servowalk/qp/simd_packet.hpp"

namespace servowalk::qp {

// Rows of a matrix in single precision, for products whose result only guides a choice: G&I's
// pick of the constraint to add, which the solver then checks in double. A row's span is half
// the bytes: the controller-shaped C's spans (150 × 70) take 54 KB in double, more than this
// machine's 48 KB L1 data cache, and 28 KB in single precision (docs/qp.md, session 17).
using SingleRowMajorMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

static_assert(kPaddedRows % kSinglePacketSize == 0, "spans must come in whole single packets");

// F(i, j) = M(i, j) rounded to single precision for the `rows` rows from `first` and the
// columns j of `span`; F has M's shape.
void roundRows(const RowMajorMatrix& M, Eigen::Index first, Eigen::Index rows, NonzeroSpan span,
               SingleRowMajorMatrix& F);

// y(i) = F(first + i, span) x(span) for i < rows, summed in single precision; x has F's column
// count, its entries aligned like Eigen's allocations.
void multiplySingleRows(const SingleRowMajorMatrix& F, Eigen::Index first, Eigen::Index rows,
                        NonzeroSpan span, const float* x, float* y);

}  // namespace servowalk::qp
