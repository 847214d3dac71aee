#include "servowalk/sim/sensor_reader.hpp"

#include <mujoco/mujoco.h>

#include <stdexcept>
#include <string>

#include "servowalk/sim/mjcf_writer.hpp"

namespace servowalk::sim {

namespace {

int sensorAddress(const mjModel* model, const std::string& name, int dimension) {
  const int id = mj_name2id(model, mjOBJ_SENSOR, name.c_str());
  if (id < 0 || model->sensor_dim[id] != dimension) {
    throw std::invalid_argument("the MuJoCo scene has no " + std::to_string(dimension) +
                                "-dimensional sensor '" + name + "' (scenes from writeSceneMjcf)");
  }
  return model->sensor_adr[id];
}

Eigen::Quaterniond quaternion(const double* wxyz) {
  return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).normalized();
}

}  // namespace

SensorReader::SensorReader(const Simulation& simulation, const model::RobotModule& module)
    : njoints_(module.model.njoints()) {
  const mjModel* model = simulation.mujocoModel();
  const std::string first = njoints_ > 0 ? module.model.jointName(0) : "";
  joint_positions_ = njoints_ > 0 ? sensorAddress(model, "q_" + first, 1) : 0;
  // writeSceneMjcf writes position then velocity per joint, in joint order: check the layout.
  for (int j = 0; j < njoints_; ++j) {
    const std::string& name = module.model.jointName(j);
    if (sensorAddress(model, "q_" + name, 1) != joint_positions_ + 2 * j ||
        sensorAddress(model, "v_" + name, 1) != joint_positions_ + 2 * j + 1) {
      throw std::invalid_argument("the MuJoCo scene's joint sensors are not in joint order");
    }
  }
  imu_quat_ = sensorAddress(model, "imu_quat", 4);
  imu_gyro_ = sensorAddress(model, "imu_gyro", 3);
  imu_accelerometer_ = sensorAddress(model, "imu_accelerometer", 3);
  for (int side = 0; side < 2; ++side) {
    const std::string site = kForceTorqueSiteNames[side];
    force_[side] = sensorAddress(model, site + "_force", 3);
    torque_[side] = sensorAddress(model, site + "_torque", 3);
  }
  truth_pos_ = sensorAddress(model, "truth_framepos", 3);
  truth_quat_ = sensorAddress(model, "truth_framequat", 4);
  truth_linvel_ = sensorAddress(model, "truth_framelinvel", 3);
  truth_angvel_ = sensorAddress(model, "truth_frameangvel", 3);
}

wbc::SensorReadings SensorReader::makeReadings() const {
  wbc::SensorReadings readings;
  readings.joint_positions = Eigen::VectorXd::Zero(njoints_);
  readings.joint_velocities = Eigen::VectorXd::Zero(njoints_);
  return readings;
}

void SensorReader::read(const Simulation& simulation, wbc::SensorReadings& out) const {
  const double* data = simulation.mujocoData()->sensordata;
  out.stamp = simulation.derivedTime();
  for (int j = 0; j < njoints_; ++j) {
    out.joint_positions[j] = data[joint_positions_ + 2 * j];
    out.joint_velocities[j] = data[joint_positions_ + 2 * j + 1];
  }
  out.imu.orientation = quaternion(data + imu_quat_);
  out.imu.angular_velocity = Eigen::Map<const Eigen::Vector3d>(data + imu_gyro_);
  out.imu.linear_acceleration = Eigen::Map<const Eigen::Vector3d>(data + imu_accelerometer_);
  for (int side = 0; side < 2; ++side) {
    out.foot_wrenches[side] << Eigen::Map<const Eigen::Vector3d>(data + force_[side]),
        Eigen::Map<const Eigen::Vector3d>(data + torque_[side]);
  }
}

BaseTruth SensorReader::truth(const Simulation& simulation) const {
  const double* data = simulation.mujocoData()->sensordata;
  BaseTruth out;
  out.p_world_base = Eigen::Map<const Eigen::Vector3d>(data + truth_pos_);
  out.quat_world_base = quaternion(data + truth_quat_);
  out.v_world_base = Eigen::Map<const Eigen::Vector3d>(data + truth_linvel_);
  out.w_world_base = Eigen::Map<const Eigen::Vector3d>(data + truth_angvel_);
  return out;
}

}  // namespace servowalk::sim
