#include "servowalk/sim/state_bridge.hpp"

#include <Eigen/Geometry>

namespace servowalk::sim {

namespace {

// Our quaternion storage (x, y, z, w) at q[3:7].
Eigen::Quaterniond ourQuaternion(const Eigen::Ref<const Eigen::VectorXd>& q) {
  return Eigen::Quaterniond(q[6], q[3], q[4], q[5]).normalized();
}

}  // namespace

void toMujocoState(const Eigen::Ref<const Eigen::VectorXd>& q,
                   const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> qpos,
                   Eigen::Ref<Eigen::VectorXd> qvel) {
  const Eigen::Quaterniond quat_world_base = ourQuaternion(q);
  qpos = q;
  qpos.segment<4>(3) << quat_world_base.w(), quat_world_base.x(), quat_world_base.y(),
      quat_world_base.z();
  qvel = v;
  qvel.head<3>() = quat_world_base.toRotationMatrix() * v.head<3>();
}

void fromMujocoState(const Eigen::Ref<const Eigen::VectorXd>& qpos,
                     const Eigen::Ref<const Eigen::VectorXd>& qvel, Eigen::Ref<Eigen::VectorXd> q,
                     Eigen::Ref<Eigen::VectorXd> v) {
  const Eigen::Quaterniond quat_world_base =
      Eigen::Quaterniond(qpos[3], qpos[4], qpos[5], qpos[6]).normalized();
  q = qpos;
  q.segment<4>(3) = quat_world_base.coeffs();
  v = qvel;
  v.head<3>() = quat_world_base.toRotationMatrix().transpose() * qvel.head<3>();
}

void mujocoVelocityMap(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::MatrixXd> T) {
  T.setIdentity();
  T.topLeftCorner<3, 3>() = ourQuaternion(q).toRotationMatrix();
}

}  // namespace servowalk::sim
