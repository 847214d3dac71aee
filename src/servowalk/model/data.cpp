#include "servowalk/model/data.hpp"

namespace servowalk::model {

Data::Data(const Model& model)
    : oMi(model.nbodies),
      ov(model.nbodies, Vector6d::Zero()),
      oa(model.nbodies, Vector6d::Zero()),
      oYi(model.nbodies, Matrix6d::Zero()),
      J_base(Matrix6d::Zero()),
      S(model.nbodies, Vector6d::Zero()),
      oYcrb(model.nbodies, Matrix6d::Zero()),
      M(Eigen::MatrixXd::Zero(model.nv, model.nv)),
      of(model.nbodies, Vector6d::Zero()),
      tau(Eigen::VectorXd::Zero(model.nv)),
      nle(Eigen::VectorXd::Zero(model.nv)),
      subtree_mass(model.nbodies, 0.0),
      subtree_com(model.nbodies, Eigen::Vector3d::Zero()),
      J_com(Eigen::Matrix3Xd::Zero(3, model.nv)) {}

}  // namespace servowalk::model
