#include "servowalk/control/stabilizer.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>

#include "servowalk/model/frames.hpp"

namespace servowalk::control {

namespace {

// One leak step toward zero over time constant T: x ← x (1 − dt / T).
template <typename T>
void leak(T& value, double dt, double time_constant) {
  value *= std::max(0.0, 1.0 - dt / time_constant);
}

}  // namespace

Stabilizer::Stabilizer(const model::RobotModule& robot, const StabilizerSettings& settings,
                       double dt)
    : robot_(robot),
      settings_(settings),
      dt_(dt),
      mass_(robot.model.totalMass()),
      distribution_(robot, settings.distribution),
      soles_{robot.left_foot.frame, robot.right_foot.frame},
      touchdown_force_(settings.touchdown_weight_share * mass_ * robot.model.gravity.norm()),
      J_(Eigen::MatrixXd::Zero(6, robot.model.nv)),
      joint_offsets_(Eigen::VectorXd::Zero(robot.model.njoints())) {}

void Stabilizer::reset() {
  dcm_integral_.setZero();
  dcm_error_.setZero();
  zmp_desired_.setZero();
  rotations_ = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  heights_ = {0.0, 0.0};
  swing_proportional_ = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  swing_rates_ = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  descents_ = {0.0, 0.0};
  height_difference_ = 0.0;
  swinging_ = {false, false};
  touched_ = {false, false};
  touching_ = {true, true};
  touch_height_ = {0.0, 0.0};
  floor_offset_ = 0.0;
  distribution_failures_ = 0;
  joint_offsets_.setZero();
}

void Stabilizer::update(const Input& input) {
  const model::Model& model = robot_.model;
  const walking::WalkingReferences& plan = *input.plan;
  const model::Data& measured = *input.measured;
  const double omega = input.omega;
  // 1. DCM feedback (Caron et al. 2019, §IV-B).
  const Eigen::Vector2d c = measured.p_world_com.head<2>();
  const Eigen::Vector2d xi = c + measured.v_world_com.head<2>() / omega;
  const Eigen::Vector2d xi_ref = plan.com_position.head<2>() + plan.com_velocity.head<2>() / omega;
  const Eigen::Vector2d zmp_ref =
      plan.com_position.head<2>() - plan.com_acceleration.head<2>() / (omega * omega);
  dcm_error_ = xi - xi_ref;
  dcm_integral_ += dt_ * dcm_error_;
  leak(dcm_integral_, dt_, settings_.dcm_integral_time_constant);
  zmp_desired_ =
      zmp_ref + settings_.dcm_gain * dcm_error_ + settings_.dcm_integral_gain * dcm_integral_;
  // 2. The net wrench through the desired ZMP, distributed between the feet on the floor.
  Eigen::Vector3d force;
  force << mass_ * omega * omega * (c - zmp_desired_), -mass_ * model.gravity.z();
  const Eigen::Vector3d zmp(zmp_desired_.x(), zmp_desired_.y(), input.floor_z);
  const std::array<model::SE3, 2> X_world_sole{model::framePlacement(model, measured, soles_[0]),
                                               model::framePlacement(model, measured, soles_[1])};
  const std::array<bool, 2> stance{input.planned_contact[0] && input.sensed_contact[0],
                                   input.planned_contact[1] && input.sensed_contact[1]};
  if (!distribution_.distribute(force, zmp.cross(force), X_world_sole, stance, input.left_share)) {
    ++distribution_failures_;
  }
  // 3. Admittance, as joint offsets.
  admittance(input, X_world_sole);
  jointsFromSoles(*input.solved, X_world_sole);
}

void Stabilizer::admittance(const Input& input, const std::array<model::SE3, 2>& X_world_sole) {
  const double max_rotation = settings_.max_foot_rotation;
  const double max_height = settings_.max_height_difference;
  for (int side = 0; side < 2; ++side) {
    Eigen::Vector2d& rotation = rotations_[side];
    double& height = heights_[side];
    const bool planned = input.planned_contact[side];
    const bool sensed = input.sensed_contact[side];
    const bool in_air = airborne(side, input, X_world_sole[side]);
    const Eigen::Matrix3d Rt = X_world_sole[side].R.transpose();
    if (planned && sensed) {
      // Stance: the sole turns toward its desired CoP.
      const Eigen::Vector3d tau_desired = Rt * distribution_.wrench(side).tail<3>();
      const Eigen::Vector3d tau_measured = Rt * input.forces->groundWrench(side).tail<3>();
      const Eigen::Vector2d rate =
          -settings_.cop_admittance * (tau_desired - tau_measured).head<2>();
      const double max_rate = settings_.max_rotation_rate;
      rotation += dt_ * rate.cwiseMax(-max_rate).cwiseMin(max_rate);
    } else if (in_air) {
      swing(side, input, X_world_sole[side]);
      continue;
    } else if (planned && !touching(side, input)) {
      // Landing late: down until the floor is felt.
      height -= dt_ * settings_.landing_speed;
    }
    // Lifting off (sensed, not planned) or landed: the offsets hold; the proportional part
    // stays in the integral's.
    rotation += swing_proportional_[side].head<2>();
    height += swing_proportional_[side].z();
    swing_proportional_[side].setZero();
    rotation = rotation.cwiseMax(-max_rotation).cwiseMin(max_rotation);
    height = std::clamp(height, -max_height, max_height);
  }
  const bool double_support = input.planned_contact[0] && input.sensed_contact[0] &&
                              input.planned_contact[1] && input.sensed_contact[1];
  if (double_support) {
    const double desired = distribution_.wrench(0)[2] - distribution_.wrench(1)[2];
    const double measured = input.forces->normalForce(0) - input.forces->normalForce(1);
    height_difference_ -= dt_ * settings_.force_difference_admittance * (desired - measured);
    height_difference_ = std::clamp(height_difference_, -max_height, max_height);
  } else {
    leak(height_difference_, dt_, settings_.leak_time_constant);
  }
}

bool Stabilizer::touching(int side, const Input& input) {
  touching_[side] = input.forces->normalForce(side) > touchdown_force_;
  return touching_[side];
}

bool Stabilizer::airborne(int side, const Input& input, const model::SE3& X_world_sole) {
  const bool planned = input.planned_contact[side];
  const bool touching = this->touching(side, input);
  if (!planned && !touching && !touched_[side]) {
    if (!swinging_[side]) {
      swing_rates_[side].setZero();
    }
    swinging_[side] = true;
  }
  // A touchdown is the floor felt while the plan puts the sole down or is about to: earlier,
  // a lift-off's rebound or the foot's own accelerations.
  const walking::FootReference& foot = input.plan->feet[side];
  const bool landing = planned || foot.in_contact ||
                       (foot.velocity.z() < 0.0 && foot.position.z() < settings_.touchdown_height);
  if (swinging_[side] && touching && !touched_[side] && landing) {
    touched_[side] = true;
    touch_height_[side] = X_world_sole.p.z();
    floor_offset_ = touch_height_[side] - input.floor_z;
  }
  if (planned && touched_[side]) {
    swinging_[side] = false;
    touched_[side] = false;
  }
  if (!swinging_[side] || touched_[side]) {
    descents_[side] = 0.0;
  }
  return !planned && swinging_[side];
}

void Stabilizer::swing(int side, const Input& input, const model::SE3& X_world_sole) {
  // The measured sole follows the plan's roll and pitch and its height above the floor found at
  // touchdown; once touched down, it stays at the height where it touched.
  const model::SE3& X_ref = input.X_world_sole_ref[side];
  const Eigen::AngleAxisd to_plan(X_world_sole.R.transpose() * X_ref.R);
  const Eigen::Vector3d turn = to_plan.angle() * to_plan.axis();
  if (!touched_[side] && input.plan->feet[side].in_contact) {
    // Landing late, the plan's sole down and the controller's contact waiting for the floor:
    // the target descends until the floor is felt.
    descents_[side] += dt_ * settings_.landing_speed;
  }
  const double z_target =
      touched_[side] ? touch_height_[side] : X_ref.p.z() + floor_offset_ - descents_[side];
  const Eigen::Vector3d error(turn.x(), turn.y(), z_target - X_world_sole.p.z());
  Eigen::Vector3d& rate = swing_rates_[side];
  rate += dt_ * settings_.swing_rate_feedback * error;
  Eigen::Vector2d& rotation = rotations_[side];
  rotation += dt_ * (settings_.swing_feedback * error.head<2>() + rate.head<2>());
  double& height = heights_[side];
  height += dt_ * (settings_.swing_feedback * error.z() + rate.z());
  swing_proportional_[side] = settings_.swing_proportional * error;
  const double max_rotation = settings_.max_foot_rotation;
  const double max_height = settings_.max_height_difference;
  rotation = rotation.cwiseMax(-max_rotation).cwiseMin(max_rotation);
  height = std::clamp(height, -max_height, max_height);
}

void Stabilizer::jointsFromSoles(const model::Data& solved,
                                 const std::array<model::SE3, 2>& X_world_sole) {
  const model::Model& model = robot_.model;
  joint_offsets_.setZero();
  for (int side = 0; side < 2; ++side) {
    model::Vector6d displacement;  // of the sole relative to the base, world axes
    const Eigen::Vector3d swing = swing_proportional_[side];
    displacement << 0.0, 0.0,
        heights_[side] + swing.z() + (side == 0 ? 0.5 : -0.5) * height_difference_,
        X_world_sole[side].R * Eigen::Vector3d(rotations_[side].x() + swing.x(),
                                               rotations_[side].y() + swing.y(), 0.0);
    if (displacement.isZero(0.0)) {
      continue;
    }
    model::frameJacobian(model, solved, soles_[side], model::Reference::kLocalWorldAligned, J_);
    J_.leftCols<6>().setZero();  // the base stays: the sole moves relative to it
    // Damped least squares: δq = Jᵀ (J Jᵀ + λ² I)⁻¹ δx.
    constexpr double kDamping = 1e-6;
    Eigen::Matrix<double, 6, 6> JJt;
    JJt.noalias() = J_ * J_.transpose();
    JJt.diagonal().array() += kDamping;
    const model::Vector6d y = JJt.ldlt().solve(displacement);
    joint_offsets_.noalias() += J_.rightCols(model.njoints()).transpose() * y;
  }
}

}  // namespace servowalk::control
