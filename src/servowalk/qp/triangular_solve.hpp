#pragma once

#include <Eigen/Core>

namespace servowalk::qp {

// Which triangle of a square column-major matrix T a solve reads (the other is never read).
enum class Triangle { kLower, kUpper };

// z ← S⁻¹z for one vector, S being T's `triangle` (q×q, q = T.rows(), any column stride) or,
// with `transpose`, its transpose; inverse_diagonal(i) = 1/T(i, i). Substitution by blocks of
// kPaddedRows entries (Golub & Van Loan 2013, §3.1): each diagonal block entry by entry, its
// entries held in registers and multiplied by the reciprocals (a division's latency would
// sit on the chain of dependent steps), and the rest of z updated with the block's columns,
// or the block's dots with the entries already solved taken, in chunks of kPaddedRows. Eigen's
// triangular solve, which divides and calls a general matrix-vector product per block, is
// slower at the solver's sizes. Allocation-free.
void solveTriangularVector(const Eigen::Ref<const Eigen::MatrixXd>& T, Triangle triangle,
                           bool transpose,
                           const Eigen::Ref<const Eigen::VectorXd>& inverse_diagonal,
                           Eigen::Ref<Eigen::VectorXd> z);

}  // namespace servowalk::qp
