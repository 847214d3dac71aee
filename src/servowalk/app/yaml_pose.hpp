#pragma once

#include <Eigen/Core>

#include "servowalk/config/yaml_reader.hpp"
#include "servowalk/model/se3.hpp"

namespace servowalk::app {

// The rotation of a `rpy_deg: [roll, pitch, yaw]` key (degrees, each in [-360, 360]):
// R = Rz(yaw) Ry(pitch) Rx(roll), the URDF convention.
[[nodiscard]] Eigen::Matrix3d readRotationRpyDeg(const config::YamlReader& reader,
                                                 const std::string& key);

// A pose map `{position: [x, y, z], rpy_deg: [r, p, y]}` (m within ±max_position, degrees);
// rpy_deg is optional (identity).
[[nodiscard]] model::SE3 readPose(const config::YamlReader& pose, double max_position);

}  // namespace servowalk::app
