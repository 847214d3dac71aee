#include "servowalk/sim/standing_pose.hpp"

#include <algorithm>

#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"

namespace servowalk::sim {

Eigen::VectorXd halfSittingOnFloor(const model::RobotModule& module) {
  const model::Model& model = module.model;
  model::Data data(model);
  Eigen::VectorXd q = module.half_sitting;
  model::forwardKinematics(model, data, q, Eigen::VectorXd::Zero(model.nv));
  const double z_left = model::framePlacement(model, data, module.left_foot.frame).p.z();
  const double z_right = model::framePlacement(model, data, module.right_foot.frame).p.z();
  q[2] -= std::min(z_left, z_right);
  return q;
}

}  // namespace servowalk::sim
