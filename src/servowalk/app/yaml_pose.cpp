#include "servowalk/app/yaml_pose.hpp"

#include <Eigen/Geometry>
#include <numbers>

namespace servowalk::app {

Eigen::Matrix3d readRotationRpyDeg(const config::YamlReader& reader, const std::string& key) {
  const Eigen::Vector3d rpy = reader.vector(key, 3, -360.0, 360.0) * std::numbers::pi / 180.0;
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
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
