#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "servowalk/model/robot_module.hpp"
#include "servowalk/sim/simulation.hpp"
#include "servowalk/wbc/sensor_readings.hpp"

namespace servowalk::sim {

// The floating base's true state, for grading an estimator: pose and velocities in world axes.
struct BaseTruth {
  Eigen::Vector3d p_world_base = Eigen::Vector3d::Zero();  // m
  Eigen::Quaterniond quat_world_base = Eigen::Quaterniond::Identity();
  Eigen::Vector3d v_world_base = Eigen::Vector3d::Zero();  // m/s, world axes
  Eigen::Vector3d w_world_base = Eigen::Vector3d::Zero();  // rad/s, world axes
};

// Reads the robot module's MuJoCo sensors of a scene from writeSceneMjcf (encoders, the IMU, the
// feet's force/torque sensors) into wbc::SensorReadings, and the base's true state at the same
// instant (Simulation::derivedTime). Allocation-free once built.
class SensorReader {
 public:
  // Throws std::invalid_argument naming a sensor the scene lacks.
  SensorReader(const Simulation& simulation, const model::RobotModule& module);

  // `out` must be sized (njoints) by makeReadings or by a previous read.
  void read(const Simulation& simulation, wbc::SensorReadings& out) const;
  [[nodiscard]] BaseTruth truth(const Simulation& simulation) const;
  // Readings sized for the module's joints.
  [[nodiscard]] wbc::SensorReadings makeReadings() const;

 private:
  int njoints_;
  int joint_positions_;  // sensordata address of the first joint's position (then velocity)
  int imu_quat_;
  int imu_gyro_;
  int imu_accelerometer_;
  std::array<int, 2> force_;
  std::array<int, 2> torque_;
  int truth_pos_;
  int truth_quat_;
  int truth_linvel_;
  int truth_angvel_;
};

}  // namespace servowalk::sim
