#include "servowalk/qp/aligned_outer_product.hpp"

namespace servowalk::qp {

void subtractAlignedOuterProduct(const Eigen::Ref<const Eigen::VectorXd>& w,
                                 const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::MatrixXd& M,
                                 Eigen::Index r, Eigen::Index c, Eigen::Index h) {
  const Eigen::Map<const Eigen::VectorXd, Eigen::AlignedMax> w_head(w.data(), h);
  for (Eigen::Index j = 0; j < v.size(); ++j) {
    Eigen::Map<Eigen::VectorXd, Eigen::AlignedMax> column(&M(r, c + j), h);
    column -= v(j) * w_head;
  }
}

}  // namespace servowalk::qp
