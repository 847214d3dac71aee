#pragma once

#include <Eigen/Core>
#include <optional>

#include "servowalk/model/data.hpp"
#include "servowalk/wbc/whole_body_qp.hpp"

namespace servowalk::wbc {

// The zero-moment point of the QP's last contact wrenches on the plane z = 0 of the world
// (flat ground), at the contact frames of `data`'s kinematics: with F and M the net contact
// force and moment about the world origin, p = (−M_y / F_z, M_x / F_z) (m, world x-y). nullopt
// when the contacts carry at most `min_normal_force` (N) along z, where it is undefined.
[[nodiscard]] std::optional<Eigen::Vector2d> contactZmp(const WholeBodyQp& qp,
                                                        const model::Model& model,
                                                        const model::Data& data,
                                                        double min_normal_force);

}  // namespace servowalk::wbc
