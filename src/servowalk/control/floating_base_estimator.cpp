#include "servowalk/control/floating_base_estimator.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "servowalk/model/configuration.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/model/yaw.hpp"

namespace servowalk::control {

FloatingBaseEstimator::FloatingBaseEstimator(const model::RobotModule& robot,
                                             const Settings& settings)
    : robot_(robot),
      contact_force_(settings.contact_weight_share * robot.model.totalMass() *
                     robot.model.gravity.norm()),
      soles_{robot.left_foot.frame, robot.right_foot.frame},
      feet_(robot),
      relative_(robot.model),
      q_relative_(model::neutralConfiguration(robot.model)),
      v_relative_(Eigen::VectorXd::Zero(robot.model.nv)),
      state_{model::neutralConfiguration(robot.model), Eigen::VectorXd::Zero(robot.model.nv)},
      anchors_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()} {}

void FloatingBaseEstimator::reset(const wbc::RobotState& state, double t) {
  state_ = state;
  model::Data data(robot_.model);
  model::forwardKinematics(robot_.model, data, state.q, state.v);
  for (int side = 0; side < 2; ++side) {
    anchors_[side] = model::framePlacement(robot_.model, data, soles_[side]).p;
  }
  was_in_contact_ = {true, true};
  last_stamp_ = t;
  align_ = true;
  const Eigen::Quaterniond quat(state.q.segment<4>(3));
  v_world_base_ = quat * Eigen::Vector3d(state.v.head<3>());
}

const wbc::RobotState& FloatingBaseEstimator::update(const wbc::SensorReadings& readings) {
  orient(readings);
  feet_.update(readings, relative_, R_world_base_);
  const std::array<double, 2> forces{feet_.normalForce(0), feet_.normalForce(1)};
  locate(readings, {forces[0] > contact_force_, forces[1] > contact_force_}, forces);
  return state_;
}

const wbc::RobotState& FloatingBaseEstimator::update(const wbc::SensorReadings& readings,
                                                     const std::array<bool, 2>& in_contact,
                                                     const std::array<double, 2>& normal_forces) {
  orient(readings);
  feet_.update(readings, relative_, R_world_base_);
  locate(readings, in_contact, normal_forces);
  return state_;
}

void FloatingBaseEstimator::orient(const wbc::SensorReadings& readings) {
  const model::Model& model = robot_.model;
  const int nj = model.njoints();
  q_relative_.tail(nj) = readings.joint_positions;
  v_relative_.tail(nj) = readings.joint_velocities;
  model::forwardKinematics(model, relative_, q_relative_, v_relative_);
  // The IMU's orientation and rate, through the joints between it and the base.
  const model::SE3 X_base_imu = model::framePlacement(model, relative_, robot_.sensors.imu);
  const Eigen::Matrix3d R_imu_world_base =
      readings.imu.orientation.toRotationMatrix() * X_base_imu.R.transpose();
  if (align_) {
    const Eigen::Matrix3d R_state = Eigen::Quaterniond(state_.q.segment<4>(3)).toRotationMatrix();
    R_world_imu_world_ = model::rotZ(model::yawOf(R_state) - model::yawOf(R_imu_world_base));
    align_ = false;
  }
  R_world_base_ = R_world_imu_world_ * R_imu_world_base;
  const Eigen::Vector3d w_base_imu_relative =
      model::frameVelocity(model, relative_, robot_.sensors.imu,
                           model::Reference::kLocalWorldAligned)
          .tail<3>();
  w_world_base_ =
      R_world_base_ * (X_base_imu.R * readings.imu.angular_velocity - w_base_imu_relative);
}

void FloatingBaseEstimator::locate(const wbc::SensorReadings& readings,
                                   const std::array<bool, 2>& in_contact,
                                   const std::array<double, 2>& normal_forces) {
  const model::Model& model = robot_.model;
  const int nj = model.njoints();
  const Eigen::Matrix3d& R_world_base = R_world_base_;
  const Eigen::Vector3d& w_world_base = w_world_base_;
  // Position and velocity: each foot on the floor stands still at its anchor, so it gives
  // p_base = anchor − R p_base_sole and v_base = −ω × (R p_base_sole) − R ṗ_base_sole.
  std::array<Eigen::Vector3d, 2> r_world;
  std::array<Eigen::Vector3d, 2> v_world;
  for (int side = 0; side < 2; ++side) {
    r_world[side] = R_world_base * model::framePlacement(model, relative_, soles_[side]).p;
    v_world[side] = -w_world_base.cross(r_world[side]) -
                    R_world_base * model::frameVelocity(model, relative_, soles_[side],
                                                        model::Reference::kLocalWorldAligned)
                                       .head<3>();
  }
  const auto blend = [&](const std::array<bool, 2>& feet, Eigen::Vector3d& p, Eigen::Vector3d& v) {
    Eigen::Vector3d p_sum = Eigen::Vector3d::Zero();
    Eigen::Vector3d v_sum = Eigen::Vector3d::Zero();
    double weights = 0.0;
    for (int side = 0; side < 2; ++side) {
      if (feet[side]) {
        const double weight = std::max(normal_forces[side], 1e-3);
        p_sum += weight * (anchors_[side] - r_world[side]);
        v_sum += weight * v_world[side];
        weights += weight;
      }
    }
    if (weights > 0.0) {
      p = p_sum / weights;
      v = v_sum / weights;
    }
    return weights > 0.0;
  };
  // First from the feet that were already down; with none, by the last velocity.
  Eigen::Vector3d p_world_base = state_.q.head<3>();
  const std::array<bool, 2> standing{in_contact[0] && was_in_contact_[0],
                                     in_contact[1] && was_in_contact_[1]};
  if (!blend(standing, p_world_base, v_world_base_)) {
    p_world_base += std::max(readings.stamp - last_stamp_, 0.0) * v_world_base_;
  }
  last_stamp_ = readings.stamp;
  // A foot that touches down anchors where that puts it, at the floor's height (the other
  // foot's anchor, or its own last one); then every foot down counts.
  for (int side = 0; side < 2; ++side) {
    if (in_contact[side] && !was_in_contact_[side]) {
      const double floor_z = standing[1 - side] ? anchors_[1 - side].z() : anchors_[side].z();
      anchors_[side] = p_world_base + r_world[side];
      anchors_[side].z() = floor_z;
    }
    was_in_contact_[side] = in_contact[side];
  }
  blend(in_contact, p_world_base, v_world_base_);

  state_.q.head<3>() = p_world_base;
  state_.q.segment<4>(3) = Eigen::Quaterniond(R_world_base).normalized().coeffs();
  state_.q.tail(nj) = readings.joint_positions;
  state_.v.head<3>() = R_world_base.transpose() * v_world_base_;
  state_.v.segment<3>(3) = R_world_base.transpose() * w_world_base;
  state_.v.tail(nj) = readings.joint_velocities;
}

}  // namespace servowalk::control
