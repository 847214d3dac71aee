#include "servowalk/model/forward_kinematics.hpp"

namespace servowalk::model {

namespace {

// The joint's unit motion in its own body frame: [0; axis] for a revolute, [axis; 0] for a
// prismatic joint.
Vector6d jointMotionAxis(const Model& model, int body) {
  Vector6d S = Vector6d::Zero();
  if (model.joint_types[body] == JointType::kRevolute) {
    S.tail<3>() = model.joint_axes[body];
  } else {
    S.head<3>() = model.joint_axes[body];
  }
  return S;
}

// X_parent_body at configuration q: the joint at multiplier · q[idx_q] + offset.
SE3 jointPlacement(const Model& model, int body, const Eigen::Ref<const Eigen::VectorXd>& q) {
  const double q_joint =
      model.mimic_multiplier[body] * q[model.idx_q[body]] + model.mimic_offset[body];
  return model.X_parent_body[body] *
         jointMotion(model.joint_types[body], model.joint_axes[body], q_joint);
}

}  // namespace

SE3 jointMotion(JointType type, const Eigen::Vector3d& axis, double q) {
  if (type == JointType::kRevolute) {
    return {Eigen::AngleAxisd(q, axis).toRotationMatrix(), Eigen::Vector3d::Zero()};
  }
  return {Eigen::Matrix3d::Identity(), axis * q};
}

namespace {

void baseKinematics(Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& v,
                    const Eigen::Ref<const Eigen::VectorXd>& a) {
  const Eigen::Quaterniond quat(q[6], q[3], q[4], q[5]);
  SE3& oM0 = data.oMi[0];
  oM0.R = quat.normalized().toRotationMatrix();
  oM0.p = q.head<3>();
  // Columns of the base: the action of oM0 on the unit body-frame twists.
  data.J_base.block<3, 3>(0, 0) = oM0.R;
  data.J_base.block<3, 3>(3, 0).setZero();
  data.J_base.block<3, 3>(0, 3) = skew(oM0.p) * oM0.R;
  data.J_base.block<3, 3>(3, 3) = oM0.R;
  data.ov[0] = data.J_base * v.head<6>();
  // d/dt (oM0 · v_base) = oM0 · v̇_base + ov0 x ov0, and the last term vanishes.
  data.oa[0] = data.J_base * a.head<6>();
}

template <bool kWithAcceleration>
void forwardPass(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                 const Eigen::Ref<const Eigen::VectorXd>& v,
                 const Eigen::Ref<const Eigen::VectorXd>& a) {
  baseKinematics(data, q, v, a);
  data.oYi[0] = data.oMi[0].actInertia(model.inertias[0]).matrix();
  for (int i = 1; i < model.nbodies; ++i) {
    const int parent = model.parents[i];
    const int iv = model.idx_v[i];
    data.oMi[i] = data.oMi[parent] * jointPlacement(model, i, q);
    const Vector6d& S = data.S[i] =
        model.mimic_multiplier[i] * data.oMi[i].actMotion(jointMotionAxis(model, i));
    const Vector6d v_joint = S * v[iv];
    data.ov[i] = data.ov[parent] + v_joint;
    data.oa[i] = data.oa[parent] + crossMotion(data.ov[i], v_joint);
    if constexpr (kWithAcceleration) {
      data.oa[i] += S * a[iv];
    }
    data.oYi[i] = data.oMi[i].actInertia(model.inertias[i]).matrix();
  }
}

}  // namespace

void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v,
                       const Eigen::Ref<const Eigen::VectorXd>& a) {
  forwardPass<true>(model, data, q, v, a);
}

void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v) {
  // The base acceleration is read from `a` in both passes; a zero-filled map of size 6 serves.
  static const Vector6d kZero = Vector6d::Zero();
  forwardPass<false>(model, data, q, v, kZero);
}

}  // namespace servowalk::model
