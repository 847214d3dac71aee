#pragma once

#include <Eigen/Core>

#include "servowalk/qp/problem.hpp"

namespace servowalk::qp {

// Products on blocks of the factors' padded columns (padding.hpp) and of C's padded rows: h
// (the length of each column or row taken) is a multiple of kPaddedRows, and every column or
// row taken, as well as w, x and y, starts on Eigen's largest packet boundary, as they do in
// storage allocated by Eigen with its rows padded. Up to 160 entries the length is a
// compile-time constant (a fixed-size Eigen map), so that the vector every column meets (w, x,
// the sum) stays in registers and no column works out its alignment and length at run time.

// M(r:r+h, c+j) ← M(r:r+h, c+j) − v(j)·w(0:h) for every j < v.size(), with w of at least h
// entries: the rank-one update of the factors' column blocks.
void subtractAlignedOuterProduct(const Eigen::Ref<const Eigen::VectorXd>& w,
                                 const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::MatrixXd& M,
                                 Eigen::Index r, Eigen::Index c, Eigen::Index h);

// y(j) = s·M(r:r+h, c+j)ᵀ x(0:h) for j < y.size(), x pointing at h entries.
void multiplyAlignedTranspose(const Eigen::MatrixXd& M, Eigen::Index r, Eigen::Index c,
                              Eigen::Index h, const double* x, double s,
                              Eigen::Ref<Eigen::VectorXd> y);

// y(0:h) = M(r:r+h, c:c+k) x(0:k), k = x.size(), y pointing at h entries.
void multiplyAligned(const Eigen::MatrixXd& M, Eigen::Index r, Eigen::Index c, Eigen::Index h,
                     const Eigen::Ref<const Eigen::VectorXd>& x, double* y);

// Rows of a matrix in single precision, for products whose result only guides a choice (G&I's
// pick of the constraint to add, which the solver then checks in double): a row takes half the
// bytes, so that C and J together stay closer to the L1 data cache's size.
using SingleRowMajorMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// y(i) = M(first + i, c:c+h) x(0:h) for i < y.size(): rows of a row-major M.
void multiplyAlignedRows(const RowMajorMatrix& M, Eigen::Index first, Eigen::Index c,
                         Eigen::Index h, const double* x, Eigen::Ref<Eigen::VectorXd> y);
// The same in single precision, summed in single precision (F's rows and x need not start on a
// packet boundary).
void multiplyAlignedRows(const SingleRowMajorMatrix& F, Eigen::Index first, Eigen::Index c,
                         Eigen::Index h, const float* x, Eigen::Ref<Eigen::VectorXf> y);

}  // namespace servowalk::qp
