#pragma once

#include <Eigen/Core>

namespace servowalk::qp {

// M(r:r+h, c+j) ← M(r:r+h, c+j) − v(j)·w(0:h) for every j < v.size(), with w of at least h
// entries: the rank-one update of the factors' column blocks. w and the columns must start
// on Eigen's largest packet boundary (≤ 64 bytes), as they do in the factors, which are
// allocated by Eigen with their rows padded (padding.hpp) and r a multiple of 8. Eigen's
// outer product works out each column's alignment at run time, which at these heights
// (≤ 160 rows) costs as much as the column's own few packets.
void subtractAlignedOuterProduct(const Eigen::Ref<const Eigen::VectorXd>& w,
                                 const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::MatrixXd& M,
                                 Eigen::Index r, Eigen::Index c, Eigen::Index h);

}  // namespace servowalk::qp
