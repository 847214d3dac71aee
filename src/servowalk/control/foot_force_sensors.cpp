#include "servowalk/control/foot_force_sensors.hpp"

#include "servowalk/model/frames.hpp"
#include "servowalk/wbc/contact_zmp.hpp"

namespace servowalk::control {

FootForceSensors::FootForceSensors(const model::RobotModule& robot) : robot_(robot) {}

void FootForceSensors::update(const wbc::SensorReadings& readings, const model::Data& relative,
                              const Eigen::Matrix3d& R_world_base) {
  const model::Model& model = robot_.model;
  const std::array<int, 2> soles{robot_.left_foot.frame, robot_.right_foot.frame};
  // In the base's axes, about points relative to the base, then turned to the world's.
  const Eigen::Vector3d gravity = R_world_base.transpose() * model.gravity;
  for (int side = 0; side < 2; ++side) {
    const int sensor = robot_.sensors.force_torque[side];
    const int body = model.frames[sensor].body;
    const model::SE3 X_base_sensor = model::framePlacement(model, relative, sensor);
    const Eigen::Vector3d o = model::framePlacement(model, relative, soles[side]).p;
    const Eigen::Vector3d c = relative.oMi[body].actPoint(model.inertias[body].com);
    const Eigen::Vector3d weight = model.inertias[body].mass * gravity;
    const Eigen::Vector3d f_leg = X_base_sensor.R * readings.foot_wrenches[side].head<3>();
    const Eigen::Vector3d tau_leg = X_base_sensor.R * readings.foot_wrenches[side].tail<3>();
    const Eigen::Vector3d f = -f_leg - weight;
    const Eigen::Vector3d tau =
        -tau_leg - (X_base_sensor.p - o).cross(f_leg) - (c - o).cross(weight);
    wrenches_[side] << R_world_base * f, R_world_base * tau;
    r_world_sole_[side] = R_world_base * o;
  }
}

model::Vector6d forceTorqueReading(const model::RobotModule& robot, const model::Data& data,
                                   int side, const model::Vector6d& floor) {
  const model::Model& model = robot.model;
  const int sensor = robot.sensors.force_torque[side];
  const int body = model.frames[sensor].body;
  const model::SE3 X_world_sensor = model::framePlacement(model, data, sensor);
  const int sole = side == 0 ? robot.left_foot.frame : robot.right_foot.frame;
  const Eigen::Vector3d o = model::framePlacement(model, data, sole).p;
  const Eigen::Vector3d c = data.oMi[body].actPoint(model.inertias[body].com);
  const Eigen::Vector3d weight = model.inertias[body].mass * model.gravity;
  const Eigen::Vector3d f_leg = -floor.head<3>() - weight;
  const Eigen::Vector3d tau_leg =
      -floor.tail<3>() - (X_world_sensor.p - o).cross(f_leg) - (c - o).cross(weight);
  model::Vector6d reading;
  reading << X_world_sensor.R.transpose() * f_leg, X_world_sensor.R.transpose() * tau_leg;
  return reading;
}

std::optional<Eigen::Vector2d> FootForceSensors::zmp(const Eigen::Vector3d& p_world_base,
                                                     double min_normal_force) const {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int side = 0; side < 2; ++side) {
    const Eigen::Vector3d f = wrenches_[side].head<3>();
    force += f;
    moment += wrenches_[side].tail<3>() + (p_world_base + r_world_sole_[side]).cross(f);
  }
  return wbc::zmpOnFloor(force, moment, min_normal_force);
}

}  // namespace servowalk::control
