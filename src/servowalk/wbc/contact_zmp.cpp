#include "servowalk/wbc/contact_zmp.hpp"

#include "servowalk/model/frames.hpp"

namespace servowalk::wbc {

std::optional<Eigen::Vector2d> zmpOnFloor(const Eigen::Vector3d& force,
                                          const Eigen::Vector3d& moment, double min_normal_force) {
  if (force.z() <= min_normal_force) {
    return std::nullopt;
  }
  return Eigen::Vector2d(-moment.y() / force.z(), moment.x() / force.z());
}

std::optional<Eigen::Vector2d> contactZmp(const WholeBodyQp& qp, const model::Model& model,
                                          const model::Data& data, double min_normal_force) {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int c = 0; c < qp.contactCount(); ++c) {
    const model::Vector6d wrench = qp.contactWrench(c);
    const Eigen::Vector3d p = model::framePlacement(model, data, qp.contactSurface(c).frame()).p;
    const Eigen::Vector3d f = wrench.head<3>();
    force += f;
    moment += wrench.tail<3>() + p.cross(f);
  }
  return zmpOnFloor(force, moment, min_normal_force);
}

}  // namespace servowalk::wbc
