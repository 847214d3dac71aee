#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>

#include "servowalk/model/data.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/wbc/sensor_readings.hpp"

namespace servowalk::control {

// The floor's push on each foot from the feet's force/torque sensors. A sensor measures the
// wrench the leg gives its foot's body; with the foot at rest on the floor (Newton–Euler for
// the foot body alone) the floor's wrench at the sole frame o is
//   f = −f_leg − m g,   τ_o = −τ_leg − (s − o) × f_leg − (c − o) × m g,
// s the sensor, c the foot body's CoM, m its mass. A swinging foot's own inertia then reads as
// a small force, well below a contact threshold.
class FootForceSensors {
 public:
  explicit FootForceSensors(const model::RobotModule& robot);

  // From the readings, the kinematics `relative` of the readings' joint angles with the base at
  // the origin (forwardKinematics with an identity base), and the base's world orientation.
  void update(const wbc::SensorReadings& readings, const model::Data& relative,
              const Eigen::Matrix3d& R_world_base);

  // Foot `side` (0 left, 1 right): the floor's wrench [f; τ] on it at its sole frame, world axes.
  [[nodiscard]] const model::Vector6d& groundWrench(int side) const { return wrenches_[side]; }
  // The floor's push along world z on foot `side` (N).
  [[nodiscard]] double normalForce(int side) const { return wrenches_[side][2]; }
  // The ZMP of both feet's wrenches on the floor z = 0 (m, world x-y), the base at
  // `p_world_base`; nullopt when the feet carry at most min_normal_force (N).
  [[nodiscard]] std::optional<Eigen::Vector2d> zmp(const Eigen::Vector3d& p_world_base,
                                                   double min_normal_force) const;

 private:
  const model::RobotModule& robot_;
  std::array<model::Vector6d, 2> wrenches_{model::Vector6d::Zero(), model::Vector6d::Zero()};
  std::array<Eigen::Vector3d, 2> r_world_sole_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
};

// What foot `side`'s force/torque sensor reads ([f; τ] in its axes) when the floor's wrench on
// the foot at rest is `floor` ([f; τ] at the sole frame, world axes), `data` the robot's world
// kinematics: the inverse of FootForceSensors::update, to make readings from a contact solution.
[[nodiscard]] model::Vector6d forceTorqueReading(const model::RobotModule& robot,
                                                 const model::Data& data, int side,
                                                 const model::Vector6d& floor);

}  // namespace servowalk::control
