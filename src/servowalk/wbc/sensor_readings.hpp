#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "servowalk/model/spatial.hpp"

namespace servowalk::wbc {

// What an inertial measurement unit reports, in the axes of its frame
// (model::RobotModule::sensors.imu).
struct ImuReading {
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // R_world_imu, its filter's
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       // rad/s, imu axes (gyro)
  // Specific force a − g (m/s², imu axes), as an accelerometer measures: +9.81 along the
  // upward axis when at rest.
  Eigen::Vector3d linear_acceleration = Eigen::Vector3d::Zero();
};

// What a humanoid's sensors report at one instant: joint encoders, a pelvis IMU and a six-axis
// force/torque sensor in each foot. This is all a state estimator of a real robot reads.
struct SensorReadings {
  double stamp = 0.0;                // s, the instant the readings describe
  Eigen::VectorXd joint_positions;   // rad (m for prismatic joints), njoints, joint order
  Eigen::VectorXd joint_velocities;  // rad/s, njoints
  ImuReading imu;
  // Per foot (left, right): the wrench [f; τ] (N, N m) the foot's body receives from the leg
  // above it, at the sensor's frame (model::RobotModule::sensors.force_torque), in its axes.
  // It excludes the foot's own weight: standing, f points down along the sole's normal.
  std::array<model::Vector6d, 2> foot_wrenches{model::Vector6d::Zero(), model::Vector6d::Zero()};
};

}  // namespace servowalk::wbc
