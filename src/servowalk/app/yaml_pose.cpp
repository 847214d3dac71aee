#include "servowalk/app/yaml_pose.hpp"

#include <numbers>

#include "servowalk/model/rpy.hpp"

namespace servowalk::app {

Eigen::Matrix3d readRotationRpyDeg(const config::YamlReader& reader, const std::string& key) {
  return model::rotationFromRpy(reader.vector(key, 3, -360.0, 360.0) * std::numbers::pi / 180.0);
}

model::SE3 readPose(const config::YamlReader& pose, double max_position) {
  model::SE3 out;
  out.p = pose.vector("position", 3, -max_position, max_position);
  if (pose.has("rpy_deg")) {
    out.R = readRotationRpyDeg(pose, "rpy_deg");
  }
  return out;
}

}  // namespace servowalk::app
