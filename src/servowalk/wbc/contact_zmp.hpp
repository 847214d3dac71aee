#pragma once

#include <Eigen/Core>
#include <optional>

#include "servowalk/model/data.hpp"
#include "servowalk/wbc/whole_body_qp.hpp"

namespace servowalk::wbc {

// The zero-moment point on the floor z = 0 of a net contact wrench on the robot: force F and
// moment M about the world origin (world axes), p = (−M_y / F_z, M_x / F_z) (m, world x-y);
// nullopt when F_z is at most `min_normal_force` (N), where it is undefined.
[[nodiscard]] std::optional<Eigen::Vector2d> zmpOnFloor(const Eigen::Vector3d& force,
                                                        const Eigen::Vector3d& moment,
                                                        double min_normal_force);

// The zero-moment point of the QP's last contact wrenches on the plane z = 0 of the world
// (flat ground), at the contact frames of `data`'s kinematics (zmpOnFloor of their sum).
[[nodiscard]] std::optional<Eigen::Vector2d> contactZmp(const WholeBodyQp& qp,
                                                        const model::Model& model,
                                                        const model::Data& data,
                                                        double min_normal_force);

}  // namespace servowalk::wbc
