#pragma once

#include <Eigen/Core>
#include <array>

#include "servowalk/control/foot_force_sensors.hpp"
#include "servowalk/model/data.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/wbc/robot_state.hpp"
#include "servowalk/wbc/sensor_readings.hpp"

namespace servowalk::control {

// Estimates the floating base from what a real robot measures (after mc_rtc's
// KinematicInertial observer): the joints from the encoders; the base's orientation and
// angular velocity from the IMU (its filter's orientation taken as drift-free, its world
// turned about the vertical onto the controller's at the first update after reset); its position
// and linear velocity from the kinematics of the feet on the floor, each foot in contact
// standing still at its anchor (where it touched down), blended by the feet's normal forces
// through double support. A foot is on the floor while its force/torque sensor reads a normal
// force above contact_weight_share of the robot's weight. A foot that touches down gets its
// anchor where the estimate puts it, at the floor's height (flat ground). With no foot on the
// floor the position integrates the last velocity. Allocation-free once built.
class FloatingBaseEstimator {
 public:
  struct Settings {
    double contact_weight_share = 0.05;  // of m g, the normal force of a foot on the floor
  };

  FloatingBaseEstimator(const model::RobotModule& robot, const Settings& settings);

  // Starts at time t (s) from a known state with both feet on the floor: the anchors are their
  // soles there.
  void reset(const wbc::RobotState& state, double t);
  // One estimate from the readings, the feet on the floor found by their sensors.
  const wbc::RobotState& update(const wbc::SensorReadings& readings);
  // The same with the feet on the floor and the floor's normal force on each (N, the blend's
  // weights) given.
  const wbc::RobotState& update(const wbc::SensorReadings& readings,
                                const std::array<bool, 2>& in_contact,
                                const std::array<double, 2>& normal_forces);

  [[nodiscard]] const wbc::RobotState& state() const { return state_; }
  // The feet's sensors at the last update (world axes of the estimated orientation).
  [[nodiscard]] const FootForceSensors& feet() const { return feet_; }
  // Whether each foot was on the floor at the last update.
  [[nodiscard]] const std::array<bool, 2>& inContact() const { return was_in_contact_; }
  // The anchors: where each foot's sole stands (m, world) while in contact.
  [[nodiscard]] const Eigen::Vector3d& anchor(int side) const { return anchors_[side]; }

 private:
  // The joints' kinematics and the base's orientation and angular velocity (IMU).
  void orient(const wbc::SensorReadings& readings);
  // The base's position and velocity from the feet on the floor.
  void locate(const wbc::SensorReadings& readings, const std::array<bool, 2>& in_contact,
              const std::array<double, 2>& normal_forces);

  const model::RobotModule& robot_;
  double contact_force_;  // N
  std::array<int, 2> soles_;
  FootForceSensors feet_;
  model::Data relative_;  // kinematics with the base at the origin, still: the joints' part
  Eigen::VectorXd q_relative_;
  Eigen::VectorXd v_relative_;
  wbc::RobotState state_;
  std::array<Eigen::Vector3d, 2> anchors_;
  std::array<bool, 2> was_in_contact_{true, true};
  double last_stamp_ = 0.0;
  Eigen::Matrix3d R_world_base_ = Eigen::Matrix3d::Identity();
  // The IMU filter's world to the controller's: a yaw, found at the first update after reset.
  Eigen::Matrix3d R_world_imu_world_ = Eigen::Matrix3d::Identity();
  bool align_ = true;
  Eigen::Vector3d w_world_base_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_world_base_ = Eigen::Vector3d::Zero();
};

}  // namespace servowalk::control
