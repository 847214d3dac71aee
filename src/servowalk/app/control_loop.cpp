#include "servowalk/app/control_loop.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include "servowalk/model/center_of_mass.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/model/standing_pose.hpp"
#include "servowalk/model/yaw.hpp"
#include "servowalk/sim/foot_contacts.hpp"
#include "servowalk/wbc/contact_zmp.hpp"

namespace servowalk::app {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

control::VisualWalkingSettings ControlLoop::controllerSettings(const Scenario& scenario) {
  control::VisualWalkingSettings settings = scenario.controller;
  // Both hands follow the posture until the scenario's reach gives one of them its weight.
  settings.whole_body.hand.weight = 0.0;
  return settings;
}

ControlLoop::ControlLoop(const Scenario& scenario, const model::RobotModule& module,
                         const model::Model& simulated, sim::Simulation& simulation)
    : scenario_(scenario),
      module_(module),
      simulation_(simulation),
      ticks_(static_cast<int>(std::lround(scenario.duration / scenario.control_period))),
      controller_(module, controllerSettings(scenario)),
      plan_(scenario.tasks, module),
      walk_(scenario.tasks.walk ? std::optional<WalkScript>(std::in_place, *scenario.tasks.walk)
                                : std::nullopt),
      grader_(scenario, module, simulated, simulation, plan_, controller_,
              walk_ ? &*walk_ : nullptr, ticks_),
      sensors_(simulation, module),
      readings_(sensors_.makeReadings()),
      position_(module),
      torque_(module),
      state_{model::halfSittingOnFloor(module), Eigen::VectorXd::Zero(module.model.nv)},
      simulated_(simulated),
      data_(simulated) {
  simulation_.setState(state_.q, state_.v);
  if (scenario.visual) {
    world_ =
        std::make_unique<VisualWorld>(*scenario.visual, module, simulation, scenario.outputs.dir);
    visual_grader_.emplace(*scenario.visual, module, *controller_.visualServo(),
                           scenario.control_period);
  }
  if (scenario.recordsPictures()) {
    recorder_ = std::make_unique<RunRecorder>(scenario, module, simulation);
  }
  controller_.reset(state_, 0.0);
  plan_.start(controller_.wholeBody(), scenario.controller.whole_body.hand.weight);
  torso_body_ = module.model.frames[module.torso].body;
  addColumns();
  extra_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(columns_.names().size()));
}

void ControlLoop::updateKinematics() {
  model::forwardKinematics(simulated_, data_, state_.q, state_.v);
  model::centerOfMass(simulated_, data_);
}

bool ControlLoop::tick(int tick, RunLog* log) {
  const double t = tick * scenario_.control_period;
  simulation_.state(state_.q, state_.v);
  updateKinematics();
  const vision::TargetObservation& observation =
      world_ ? world_->observe(simulation_) : nothing_seen_;
  plan_.apply(controller_.wholeBody(), t);
  if (walk_ && !controller_.coupling()) {
    controller_.walking()->setVelocity(walk_->velocityAt(t));
  }
  if (scenario_.state_from_sensors) {
    sensors_.read(simulation_, readings_);
  }
  const Clock::time_point start = Clock::now();
  const wbc::Command& command = scenario_.state_from_sensors
                                    ? controller_.tick(readings_, observation, t)
                                    : controller_.tick(state_, observation, t);
  tick_us_ = std::chrono::duration<double, std::micro>(Clock::now() - start).count();

  grader_.measure(tick, t, state_, data_, tick_us_);
  if (scenario_.state_from_sensors) {
    grader_.measureEstimate(controller_.estimator().state(), sensors_.truth(simulation_));
  }
  if (visual_grader_) {
    visual_grader_->measure(t, *world_, simulation_, data_, observation);
  }

  if (world_) {
    world_->moveTarget(t + scenario_.control_period, simulation_);
  }
  if (walk_) {
    simulation_.setExternalForce(torso_body_, walk_->pushAt(t));
  }
  if (!grader_.stopped()) {
    const sim::HoldResult held = hold(command);
    grader_.addHold(held.max_torque_ratio, held.status != sim::StepStatus::kOk);
  }

  if (recorder_) {
    recorder_->step(t + scenario_.control_period, simulation_);
  }
  if (log != nullptr) {
    columns_.fill(extra_);
    const bool torque_mode = scenario_.controller.whole_body.mode == wbc::ControlMode::kTorque;
    const Eigen::VectorXd& tau =
        torque_mode ? torque_.firstStepTorque() : position_.firstStepTorque();
    log->write({t, state_.q, state_.v, tau, data_.p_world_com, grader_.contacts(),
                grader_.zmpMargin(), extra_});
  }
  return !grader_.stopped();
}

sim::HoldResult ControlLoop::hold(const wbc::Command& command) {
  const int steps = scenario_.stepsPerTick();
  if (scenario_.controller.whole_body.mode == wbc::ControlMode::kTorque) {
    return torque_.hold(
        simulation_,
        {command.tau, command.q_desired, command.v_desired, command.stiffness, command.damping},
        steps);
  }
  if (scenario_.feedforward_torque) {
    return position_.hold(simulation_, command.q_desired, command.v_desired, command.tau, steps);
  }
  return position_.hold(simulation_, command.q_desired, command.v_desired, steps);
}

void ControlLoop::finish() {
  if (recorder_ && !recorder_->finish(simulation_, recorder_error_)) {
    recorder_.reset();
  }
  simulation_.state(state_.q, state_.v);
  updateKinematics();
  grader_.finish(controller_, state_, data_);
}

RunSummary ControlLoop::summarize(int ticks, double wall_time_s) const {
  RunSummary summary;
  summary.scenario = scenario_.file;
  summary.robot = module_.name;
  summary.mode = scenario_.mode;
  summary.control_ticks = ticks;
  summary.sim_time_s = ticks * scenario_.control_period;
  summary.wall_time_s = wall_time_s;
  summary.realtime_factor = wall_time_s > 0.0 ? summary.sim_time_s / wall_time_s : 0.0;
  summary.qp_failures = controller_.wholeBody().qpFailures();
  grader_.fill(summary);
  std::vector<std::string> visual_failures;
  if (visual_grader_) {
    summary.visual = visual_grader_->result(*world_);
    visual_grader_->failures(*summary.visual, visual_failures);
  }
  summary.failures = grader_.failures(summary, visual_failures, recorder_error_);
  summary.success = summary.failures.empty();
  return summary;
}

void ControlLoop::addColumns() {
  wbc::WholeBodyController& whole_body = controller_.wholeBody();
  columns_.addXyz("com_ref", [&whole_body] { return whole_body.com().referencePosition(); });
  columns_.add("err_posture", [&whole_body] { return whole_body.posture().error().norm(); });
  columns_.add("err_com", [&whole_body] { return whole_body.com().error().norm(); });
  const auto frame_task = [this](const std::string& name, const wbc::Task& task) {
    columns_.add({"err_" + name + "_pos", "err_" + name + "_rot"}, [&task](std::span<double> out) {
      out[0] = task.error().head<3>().norm();
      out[1] = task.error().tail<3>().norm();
    });
  };
  frame_task("left_foot", whole_body.foot(wbc::Foot::kLeft));
  frame_task("right_foot", whole_body.foot(wbc::Foot::kRight));
  frame_task("torso", whole_body.torso());
  frame_task("pelvis", whole_body.pelvis());
  frame_task("left_hand", whole_body.leftHand());
  frame_task("right_hand", whole_body.rightHand());
  columns_.add({"qp_left_fz", "qp_right_fz", "qp_zmp_x", "qp_zmp_y", "qp_fallback"},
               [this, &whole_body](std::span<double> out) {
                 out[0] = whole_body.qp().contactWrench(0)[2];
                 out[1] = whole_body.qp().contactWrench(1)[2];
                 const Eigen::Vector2d zmp =
                     wbc::contactZmp(whole_body.qp(), whole_body.model(), whole_body.data(),
                                     sim::FootContactSensor::kMinNormalForce)
                         .value_or(Eigen::Vector2d::Zero());
                 out[2] = zmp.x();
                 out[3] = zmp.y();
                 out[4] = whole_body.command().fallback ? 1.0 : 0.0;
               });
  columns_.add("tick_us", [this] { return tick_us_; });
  const auto measured_frame = [this](const std::string& name, int frame) {
    columns_.addXyz(name,
                    [this, frame] { return model::framePlacement(module_.model, data_, frame).p; });
  };
  measured_frame("right_hand", module_.right_hand);
  measured_frame("left_hand", module_.left_hand);
  columns_.addXyz("left_foot_ref",
                  [&whole_body] { return whole_body.foot(wbc::Foot::kLeft).reference().p; });
  columns_.addXyz("right_foot_ref",
                  [&whole_body] { return whole_body.foot(wbc::Foot::kRight).reference().p; });
  columns_.add({"left_foot_ref_yaw", "right_foot_ref_yaw"}, [&whole_body](std::span<double> out) {
    out[0] = model::yawOf(whole_body.foot(wbc::Foot::kLeft).reference().R);
    out[1] = model::yawOf(whole_body.foot(wbc::Foot::kRight).reference().R);
  });
  measured_frame("left_sole", module_.left_foot.frame);
  measured_frame("right_sole", module_.right_foot.frame);
  // The soles' tilt from the floor (rad): the z axis's x and y components.
  columns_.add({"left_sole_tilt_x", "left_sole_tilt_y", "right_sole_tilt_x", "right_sole_tilt_y"},
               [this](std::span<double> out) {
                 const std::array<int, 2> soles{module_.left_foot.frame, module_.right_foot.frame};
                 for (std::size_t side = 0; side < 2; ++side) {
                   const Eigen::Vector3d z =
                       model::framePlacement(module_.model, data_, soles[side]).R.col(2);
                   out[2 * side] = z.x();
                   out[2 * side + 1] = z.y();
                 }
               });
  columns_.add({"model_base_x", "model_base_y", "model_base_z", "model_base_qx", "model_base_qy",
                "model_base_qz", "model_base_qw"},
               [&whole_body](std::span<double> out) {
                 Eigen::Map<Eigen::Matrix<double, 7, 1>>(out.data()) =
                     whole_body.integratedConfiguration().head<7>();
               });
  columns_.add("max_joint_error", [this, &whole_body] {
    const Eigen::Index joints = module_.model.njoints();
    return (state_.q.tail(joints) - whole_body.integratedConfiguration().tail(joints))
        .cwiseAbs()
        .maxCoeff();
  });
  columns_.add({"est_base_x", "est_base_y", "est_base_z", "est_base_vx", "est_base_vy",
                "est_base_vz", "est_left_fz", "est_right_fz"},
               [this](std::span<double> out) {
                 const control::FloatingBaseEstimator& estimator = controller_.estimator();
                 const wbc::RobotState& estimate = estimator.state();
                 const Eigen::Quaterniond quat(estimate.q.segment<4>(3));
                 Eigen::Map<Eigen::Vector3d>(out.data()) = estimate.q.head<3>();
                 Eigen::Map<Eigen::Vector3d>(out.data() + 3) =
                     quat * Eigen::Vector3d(estimate.v.head<3>());
                 out[6] = estimator.feet().normalForce(0);
                 out[7] = estimator.feet().normalForce(1);
               });
  if (controller_.stabilizer() != nullptr) {
    columns_.add(
        {"stab_zmp_x", "stab_zmp_y", "stab_dcm_error_x", "stab_dcm_error_y", "sensed_zmp_x",
         "sensed_zmp_y", "stab_left_fz", "stab_right_fz", "stab_height_difference",
         "stab_left_roll", "stab_left_pitch", "stab_right_roll", "stab_right_pitch",
         "stab_left_height", "stab_right_height", "stab_floor_offset"},
        [this](std::span<double> out) {
          const control::Stabilizer& stabilizer = *controller_.stabilizer();
          const control::FloatingBaseEstimator& estimator = controller_.estimator();
          const Eigen::Vector2d sensed = estimator.feet()
                                             .zmp(estimator.state().q.head<3>(), 1.0)
                                             .value_or(Eigen::Vector2d::Constant(kNaN));
          out[0] = stabilizer.desiredZmp().x();
          out[1] = stabilizer.desiredZmp().y();
          out[2] = stabilizer.dcmError().x();
          out[3] = stabilizer.dcmError().y();
          out[4] = sensed.x();
          out[5] = sensed.y();
          out[6] = stabilizer.distribution().wrench(0)[2];
          out[7] = stabilizer.distribution().wrench(1)[2];
          out[8] = stabilizer.heightDifference();
          out[9] = stabilizer.footRotation(0).x();
          out[10] = stabilizer.footRotation(0).y();
          out[11] = stabilizer.footRotation(1).x();
          out[12] = stabilizer.footRotation(1).y();
          out[13] = stabilizer.footHeight(0);
          out[14] = stabilizer.footHeight(1);
          out[15] = stabilizer.floorOffset();
        });
  }
  columns_.add("walk_dcm_divergence", [this] {
    return controller_.walking() ? controller_.walking()->dcmDivergence() : 0.0;
  });
  if (visual_grader_) {
    visual_grader_->addColumns(columns_);
  }
  if (const control::CouplingSupervisor* coupling = controller_.coupling()) {
    const control::VisualServo& servo = *controller_.visualServo();
    columns_.add({"coupling_t_x", "coupling_theta_gaze", "coupling_vx_unbounded",
                  "coupling_yaw_rate_unbounded", "coupling_vx", "coupling_yaw_rate", "walk_vx_ref",
                  "walk_yaw_rate_ref", "coupling_walking", "coupling_hand_on", "coupling_origin_x",
                  "coupling_origin_y", "walk_vy_ref"},
                 [coupling, &servo](std::span<double> out) {
                   out[0] = coupling->errors().t_x;
                   out[1] = coupling->errors().theta_gaze;
                   out[2] = coupling->unbounded().vx;
                   out[3] = coupling->unbounded().yaw_rate;
                   out[4] = coupling->requested().vx;
                   out[5] = coupling->requested().yaw_rate;
                   out[6] = coupling->commanded().x();
                   out[7] = coupling->commanded().z();
                   out[8] = coupling->walking() ? 1.0 : 0.0;
                   out[9] = servo.handEnabled() ? 1.0 : 0.0;
                   out[10] = coupling->origin().x();
                   out[11] = coupling->origin().y();
                   out[12] = coupling->commanded().y();
                 });
  }
}

}  // namespace servowalk::app
