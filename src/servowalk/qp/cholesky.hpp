#pragma once

#include <Eigen/Core>

namespace servowalk::qp {

// The size k of the leading block of a symmetric n×n matrix (its lower triangle read) beyond
// which it is diagonal: rows k…n−1 have no off-diagonal entry. In a whole-body QP these are the
// contact-force variables, which only the constraints couple to the accelerations.
[[nodiscard]] Eigen::Index denseLeadingSize(const Eigen::Ref<const Eigen::MatrixXd>& H);

// H = L Lᵀ in place on the leading n×n block of L, which holds H's lower triangle on entry:
// L's factor overwrites it (the strict upper triangle is left as it is). L's storage is padded
// (padding.hpp: at least paddedSize(n) rows, a multiple of kPaddedRows), so that the dense
// block is factored on whole packets of rows: its columns' rows from n to the next multiple of
// kPaddedRows past the block are scratch. Only the leading denseLeadingSize block is factored
// densely (by panels); the diagonal tail's factor is its square root. Returns that size, or −1
// when H is not positive definite. Allocation-free.
[[nodiscard]] Eigen::Index choleskyInPlace(Eigen::MatrixXd& L, Eigen::Index n);

// The same with the size of the leading block given (denseLeadingSize or more): only that
// block's lower triangle and the diagonal after it are read and written (and the scratch
// rows). False when H is not positive definite.
[[nodiscard]] bool choleskyInPlace(Eigen::MatrixXd& L, Eigen::Index n, Eigen::Index dense);

// X(0:n, 0:q) ← L⁻¹X(0:n, 0:q) for an n×n Cholesky factor from choleskyInPlace whose rows
// from `dense` on are diagonal, with X's columns padded (padding.hpp: X has at least
// paddedSize(n) rows, which are left as they are past row n, and its column stride is a
// multiple of kPaddedRows), so that the updates run on whole blocks, kPaddedRows rows of L
// and kPaddedRows columns of X at once: Eigen's triangular solve is slower at these sizes
// (BM_TriangularSolve* in bench/qp/kernel_bench.cpp). panel
// (at least paddedSize(dense) × kPaddedRows) is scratch; inverse_diagonal(i) = 1/L(i, i), by
// which the diagonal blocks' substitutions and the tail multiply. Allocation-free.
void solveLowerInPlace(const Eigen::Ref<const Eigen::MatrixXd>& L, Eigen::Index dense,
                       const Eigen::Ref<const Eigen::VectorXd>& inverse_diagonal,
                       Eigen::MatrixXd& X, Eigen::Index q, Eigen::MatrixXd& panel);

// x ← L⁻¹x (or L⁻ᵀx with `transpose`) for one vector and such a factor, inverse_diagonal(i) =
// 1/L(i, i): L = [A 0; 0 D], so only A's triangle is solved with (triangular_solve.hpp) and the
// tail is multiplied by D⁻¹.
void solveLowerVectorInPlace(const Eigen::Ref<const Eigen::MatrixXd>& L, Eigen::Index dense,
                             const Eigen::Ref<const Eigen::VectorXd>& inverse_diagonal,
                             bool transpose, Eigen::Ref<Eigen::VectorXd> x);

}  // namespace servowalk::qp
