#pragma once

#include <Eigen/Core>

#include "servowalk/qp/problem.hpp"

namespace servowalk::qp {

// Products on blocks of the factors' padded columns (padding.hpp) and of C's padded rows: h
// (the length of each column or row taken) is a multiple of kPaddedRows, and every column or
// row taken, as well as w, x and y, starts on Eigen's largest packet boundary (≤ 64 bytes), as
// they do in storage allocated by Eigen with its rows padded and r a multiple of 8. Up to
// 160 entries the length is a compile-time constant of the kernel, so that a vector used by
// every column (w, x, the sum) stays in registers: Eigen's own products work out each
// column's alignment and length at run time, which at these sizes costs about as much as the
// column's few packets (docs/qp.md, session 9).

// M(r:r+h, c+j) ← M(r:r+h, c+j) − v(j)·w(0:h) for every j < v.size(), with w of at least h
// entries: the rank-one update of the factors' column blocks.
void subtractAlignedOuterProduct(const Eigen::Ref<const Eigen::VectorXd>& w,
                                 const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::MatrixXd& M,
                                 Eigen::Index r, Eigen::Index c, Eigen::Index h);

// subtractAlignedOuterProduct with r = 0, then y[j] = s·M(0:h, c+j)ᵀ x(0:h) of each column it
// updated, in the same pass (x pointing at h entries): each column is read once for both, where
// a product after the update would read it again.
void subtractAlignedOuterProductThenMultiply(const Eigen::Ref<const Eigen::VectorXd>& w,
                                             const Eigen::Ref<const Eigen::VectorXd>& v,
                                             Eigen::MatrixXd& M, Eigen::Index c, Eigen::Index h,
                                             const double* x, double s, double* y);

// y(j) = s·M(r:r+h, c+j)ᵀ x(0:h) for j < y.size(), x pointing at h entries.
void multiplyAlignedTranspose(const Eigen::MatrixXd& M, Eigen::Index r, Eigen::Index c,
                              Eigen::Index h, const double* x, double s,
                              Eigen::Ref<Eigen::VectorXd> y);

// y(0:h) = M(r:r+h, c:c+k) x(0:k), k = x.size(), y pointing at h entries.
void multiplyAligned(const Eigen::MatrixXd& M, Eigen::Index r, Eigen::Index c, Eigen::Index h,
                     const Eigen::Ref<const Eigen::VectorXd>& x, double* y);

// y(i) = M(first + i, c:c+h) x(0:h) for i < y.size(): rows of a row-major M.
void multiplyAlignedRows(const RowMajorMatrix& M, Eigen::Index first, Eigen::Index c,
                         Eigen::Index h, const double* x, Eigen::Ref<Eigen::VectorXd> y);

// v(0:h) ← P_{c+k−1} ⋯ P_{c+1} P_c v(0:h) (the reverse order when `reverse`), k = count, for the
// Householder reflections P_j = I − τ_j m_j m_jᵀ whose vectors m_j = M(0:h, j) are zero
// wherever P_j does not act, τ_j = tau[j − c]. Up to 160 entries v stays in registers from
// the first reflection to the last, and each dot's products are summed as a tree: a pass of
// Q on one vector waits on each reflection's dot, update and next dot in turn.
// The same on `vectors` vectors v + i·v_stride (v_stride a multiple of kPaddedRows), up to
// three in registers together, whose chains of dots and updates the core overlaps: each takes
// the operations it would alone (which the compiler may fuse differently), and 44 reflections
// of 72 entries on 3 vectors cost 0.96 µs against 1.85 one after another (a probe).
// With pair_dots (pair_dots[j] = m_{c+j}ᵀm_{c+j+1}, from multiplyConsecutiveColumns), one
// vector meets the reflections two at a time, whose dots it takes together.
void applyAlignedReflections(const Eigen::MatrixXd& M, Eigen::Index c, Eigen::Index count,
                             Eigen::Index h, const double* tau, bool reverse, double* v,
                             Eigen::Index vectors = 1, Eigen::Index v_stride = 0,
                             const double* pair_dots = nullptr);

// y[j] = M(0:h, c+j)ᵀ M(0:h, c+j+1) for j < count: the dots of consecutive columns.
void multiplyConsecutiveColumns(const Eigen::MatrixXd& M, Eigen::Index c, Eigen::Index count,
                                Eigen::Index h, double* y);

}  // namespace servowalk::qp
