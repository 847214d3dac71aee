#include "servowalk/model/standing_pose.hpp"

#include <Eigen/Geometry>
#include <algorithm>

#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"

namespace servowalk::model {

Eigen::VectorXd halfSittingOnFloor(const RobotModule& module) {
  const Model& model = module.model;
  Data data(model);
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv);
  Eigen::VectorXd q = module.half_sitting;
  forwardKinematics(model, data, q, v);
  const Eigen::Vector3d z_world_sole = framePlacement(model, data, module.left_foot.frame).R.col(2);
  const Eigen::Quaterniond level =
      Eigen::Quaterniond::FromTwoVectors(z_world_sole, Eigen::Vector3d::UnitZ());
  Eigen::Quaterniond quat_world_base(q.segment<4>(3));
  quat_world_base = (level * quat_world_base).normalized();
  q.segment<4>(3) = quat_world_base.coeffs();
  forwardKinematics(model, data, q, v);
  const double z_left = framePlacement(model, data, module.left_foot.frame).p.z();
  const double z_right = framePlacement(model, data, module.right_foot.frame).p.z();
  q[2] -= std::min(z_left, z_right);
  return q;
}

}  // namespace servowalk::model
