#include "servowalk/model/rnea.hpp"

#include "servowalk/model/forward_kinematics.hpp"

namespace servowalk::model {

namespace {

// Backward pass of RNEA from data.ov and data.oa: body forces f_i = Y_i (a_i - a_g) +
// v_i x* Y_i v_i, accumulated towards the root and projected on the joint axes (a mimic joint's
// projection added to its leader's).
void backwardPass(const Model& model, Data& data, Eigen::VectorXd& out) {
  Vector6d a_gravity = Vector6d::Zero();
  a_gravity.head<3>() = model.gravity;
  for (int i = 0; i < model.nbodies; ++i) {
    const Vector6d momentum = data.oYi[i] * data.ov[i];
    data.of[i] = data.oYi[i] * (data.oa[i] - a_gravity) + crossForce(data.ov[i], momentum);
  }
  out.setZero();
  for (int i = model.nbodies - 1; i > 0; --i) {
    out[model.idx_v[i]] += data.S[i].dot(data.of[i]);
    data.of[model.parents[i]] += data.of[i];
  }
  out.head<6>().noalias() = data.J_base.transpose() * data.of[0];
}

}  // namespace

void rnea(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
          const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Ref<const Eigen::VectorXd>& a) {
  forwardKinematics(model, data, q, v, a);
  backwardPass(model, data, data.tau);
  data.tau += model.armature.cwiseProduct(a);
}

void nonLinearEffects(const Model& model, Data& data) {
  backwardPass(model, data, data.nle);
}

}  // namespace servowalk::model
