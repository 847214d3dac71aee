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
      J_(Eigen::MatrixXd::Zero(6, robot.model.nv)),
      joint_offsets_(Eigen::VectorXd::Zero(robot.model.njoints())) {}

void Stabilizer::reset() {
  dcm_integral_.setZero();
  dcm_error_.setZero();
  zmp_desired_.setZero();
  rotations_ = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  heights_ = {0.0, 0.0};
  swing_proportional_ = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  height_difference_ = 0.0;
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
    const Eigen::Matrix3d Rt = X_world_sole[side].R.transpose();
    if (planned && sensed) {
      // Stance: the sole turns toward its desired CoP.
      const Eigen::Vector3d tau_desired = Rt * distribution_.wrench(side).tail<3>();
      const Eigen::Vector3d tau_measured = Rt * input.forces->groundWrench(side).tail<3>();
      const Eigen::Vector2d rate =
          -settings_.cop_admittance * (tau_desired - tau_measured).head<2>();
      const double max_rate = settings_.max_rotation_rate;
      rotation += dt_ * rate.cwiseMax(-max_rate).cwiseMin(max_rate);
    } else if (!planned && !sensed) {
      // Swing: the measured sole follows the plan's height, roll and pitch.
      const model::SE3& X_ref = input.X_world_sole_ref[side];
      const Eigen::AngleAxisd to_plan(Rt * X_ref.R);  // the measured sole's turn to the plan's
      const Eigen::Vector3d turn = to_plan.angle() * to_plan.axis();
      const Eigen::Vector3d error(turn.x(), turn.y(), X_ref.p.z() - X_world_sole[side].p.z());
      rotation += dt_ * settings_.swing_feedback * error.head<2>();
      height += dt_ * settings_.swing_feedback * error.z();
      swing_proportional_[side] = settings_.swing_proportional * error;
      rotation = rotation.cwiseMax(-max_rotation).cwiseMin(max_rotation);
      height = std::clamp(height, -max_height, max_height);
      continue;
    } else if (planned && !sensed) {
      // Landing late: down until the floor is felt.
      height -= dt_ * settings_.landing_speed;
    }
    // Touching down early (sensed, not planned): the offsets hold; the proportional part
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
