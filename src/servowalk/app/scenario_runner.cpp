#include "servowalk/app/scenario_runner.hpp"

#include <Eigen/Geometry>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "servowalk/app/reference_plan.hpp"
#include "servowalk/app/run_metrics.hpp"
#include "servowalk/app/run_recorder.hpp"
#include "servowalk/app/visual_servo.hpp"
#include "servowalk/app/visual_walk.hpp"
#include "servowalk/app/walk_metrics.hpp"
#include "servowalk/app/walk_plan.hpp"
#include "servowalk/config/load_error.hpp"
#include "servowalk/model/center_of_mass.hpp"
#include "servowalk/model/crba.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/sim/foot_contacts.hpp"
#include "servowalk/sim/position_control.hpp"
#include "servowalk/sim/position_servo.hpp"
#include "servowalk/sim/standing_pose.hpp"
#include "servowalk/sim/support_polygon.hpp"
#include "servowalk/sim/torque_control.hpp"

namespace servowalk::app {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

double microseconds(Clock::duration duration) {
  return std::chrono::duration<double, std::micro>(duration).count();
}

// The support polygon of the soles that carry more than the sensor's threshold.
sim::SupportPolygon supportPolygon(const model::RobotModule& module, const model::Data& data,
                                   const sim::FloorContacts& contacts) {
  sim::SupportPolygon polygon;
  const auto add = [&](const model::Foot& foot, const sim::FootContact& contact) {
    if (contact.normalForce() > sim::FootContactSensor::kMinNormalForce) {
      polygon.addSole(model::framePlacement(module.model, data, foot.frame), foot.length,
                      foot.width);
    }
  };
  add(module.left_foot, contacts.left);
  add(module.right_foot, contacts.right);
  polygon.build();
  return polygon;
}

std::optional<double> zmpMargin(const model::RobotModule& module, const model::Data& data,
                                const sim::FloorContacts& contacts) {
  const sim::SupportPolygon polygon = supportPolygon(module, data, contacts);
  if (!contacts.zmp_valid || polygon.empty()) {
    return std::nullopt;
  }
  return polygon.signedDistance(contacts.p_world_zmp);
}

// Whether the run renders a video or screenshots (it needs an output folder).
bool recordsPictures(const Scenario& scenario) {
  return (scenario.outputs.video || scenario.outputs.screenshots) && !scenario.outputs.dir.empty();
}

// The scene's physics options, with the scenario's tagged target when it has one and the
// external camera when the run records pictures.
sim::SceneOptions sceneOptions(const Scenario& scenario, const model::RobotModule& module) {
  sim::SceneOptions options = scenario.physics;
  if (scenario.visual) {
    perception::addTaggedTarget(VisualServo::targetSpec(scenario.visual->target), options);
  }
  if (recordsPictures(scenario)) {
    addVideoCamera(scenario, module, options);
  }
  return options;
}

model::RobotModule loadModule(const Scenario& scenario) {
  model::RobotModule module = model::loadRobotModule(scenario.robot_module);
  if (scenario.friction) {
    module.friction = *scenario.friction;
  }
  return module;
}

std::string seconds(double value) {
  std::ostringstream out;
  out.precision(3);
  out << std::fixed << value << " s";
  return out.str();
}

std::string millimetres(double metres) {
  std::ostringstream out;
  out.precision(3);
  out << metres * 1000.0 << " mm";
  return out.str();
}

// The controller's tasks as the log and the summary name them.
struct NamedTask {
  const char* name;
  bool frame;  // a FramePoseTask: translation and rotation errors apart
};
constexpr std::array<NamedTask, 7> kTasks{{{"posture", false},
                                           {"com", false},
                                           {"left_foot", true},
                                           {"right_foot", true},
                                           {"torso", true},
                                           {"left_hand", true},
                                           {"right_hand", true}}};

wbc::Task& taskAt(wbc::WholeBodyController& controller, int index) {
  switch (index) {
    case 0:
      return controller.posture();
    case 1:
      return controller.com();
    case 2:
      return controller.foot(wbc::Foot::kLeft);
    case 3:
      return controller.foot(wbc::Foot::kRight);
    case 4:
      return controller.torso();
    case 5:
      return controller.leftHand();
    default:
      return controller.rightHand();
  }
}

// Translation (or whole, for non-frame tasks) and rotation error norms of a task.
std::pair<double, double> errorNorms(const wbc::Task& task, bool frame) {
  const Eigen::VectorXd& e = task.error();
  return frame ? std::pair{e.head<3>().norm(), e.tail<3>().norm()} : std::pair{e.norm(), 0.0};
}

// The controller's settings with both hand tasks at weight 0: the hands follow the posture
// until the scenario's reach gives one of them its weight.
wbc::ControllerSettings freeHands(wbc::ControllerSettings settings) {
  settings.hand.weight = 0.0;
  return settings;
}

std::vector<std::string> extraColumns(const Scenario& scenario) {
  std::vector<std::string> out{"com_ref_x", "com_ref_y", "com_ref_z"};
  for (const NamedTask& task : kTasks) {
    if (task.frame) {
      out.push_back(std::string("err_") + task.name + "_pos");
      out.push_back(std::string("err_") + task.name + "_rot");
    } else {
      out.push_back(std::string("err_") + task.name);
    }
  }
  for (const char* column :
       {"qp_left_fz",         "qp_right_fz",      "qp_zmp_x",        "qp_zmp_y",
        "qp_fallback",        "tick_us",          "right_hand_x",    "right_hand_y",
        "right_hand_z",       "left_hand_x",      "left_hand_y",     "left_hand_z",
        "left_foot_ref_x",    "left_foot_ref_y",  "left_foot_ref_z", "right_foot_ref_x",
        "right_foot_ref_y",   "right_foot_ref_z", "left_sole_x",     "left_sole_y",
        "left_sole_z",        "right_sole_x",     "right_sole_y",    "right_sole_z",
        "model_base_x",       "model_base_y",     "model_base_z",    "model_base_qx",
        "model_base_qy",      "model_base_qz",    "model_base_qw",   "max_joint_error",
        "walk_dcm_divergence"}) {
    out.emplace_back(column);
  }
  if (scenario.visual) {
    for (std::string& column : VisualServo::logColumns()) {
      out.push_back(std::move(column));
    }
  }
  if (scenario.visual && scenario.visual->coupling) {
    for (std::string& column : VisualWalk::logColumns()) {
      out.push_back(std::move(column));
    }
  }
  return out;
}

// The workspace and the state of one run, allocated before the first tick.
class ControlLoop {
 public:
  ControlLoop(const Scenario& scenario, const model::RobotModule& module,
              sim::Simulation& simulation, int ticks)
      : scenario_(scenario),
        torque_mode_(scenario.controller.mode == wbc::ControlMode::kTorque),
        module_(module),
        simulation_(simulation),
        controller_(module, freeHands(scenario.controller)),
        plan_(scenario.tasks, module),
        position_(module),
        torque_(module),
        sensor_(simulation, module.model.frames[module.left_foot.frame].body,
                module.model.frames[module.right_foot.frame].body),
        data_(module.model),
        integrated_data_(module.model),
        metrics_(module.model, scenario.criteria, ticks),
        measured_{sim::halfSittingOnFloor(module), Eigen::VectorXd::Zero(module.model.nv)},
        extra_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(extraColumns(scenario).size()))) {
    simulation_.setState(measured_.q, measured_.v);
    if (scenario.visual) {
      visual_ = std::make_unique<VisualServo>(*scenario.visual, module, simulation, controller_,
                                              scenario.outputs.dir);
      if (scenario.visual->coupling) {
        visual_walk_.emplace(*scenario.visual->coupling);
      }
    }
    if (recordsPictures(scenario)) {
      recorder_ = std::make_unique<RunRecorder>(scenario, module, simulation);
    }
    controller_.reset(measured_, 0.0);
    plan_.start(controller_, scenario.controller.hand.weight);
    if (const auto& walk = scenario.tasks.walk) {
      walk_.emplace(*walk, scenario.control_period);
      walk_->start(controller_);
      std::vector<double> starts;
      starts.reserve(walk->segments.size());
      for (int i = 0; i < static_cast<int>(walk->segments.size()); ++i) {
        starts.push_back(walk_->segmentStart(i));
      }
      const int max_stances = 2 * static_cast<int>(scenario.duration / walk->step_time) + 8;
      walk_metrics_.emplace(*walk, starts, max_stances);
      torso_body_ = module.model.frames[module.torso].body;
    }
    const double weight = module.model.totalMass() * module.model.gravity.norm();
    contact_ramp_step_ =
        1.5 * weight * scenario.control_period / scenario.controller.contact_ramp_time;
    reach_errors_.reserve(plan_.reachCheckpoints().size());
  }

  // One control tick, its log row and the physics steps up to the next tick; false once the
  // robot fell or the physics diverged.
  bool tick(int tick, RunLog* log) {
    const double time = tick * scenario_.control_period;
    simulation_.state(measured_.q, measured_.v);
    updateMeasuredModel();
    // The state the controller's QP solves at: its integrated one in position mode, the
    // measured one in torque mode. The walk and the visual tasks work in its world.
    if ((visual_ || walk_) && !torque_mode_) {
      model::forwardKinematics(module_.model, integrated_data_,
                               controller_.integratedConfiguration(),
                               controller_.integratedVelocity());
      model::centerOfMass(module_.model, integrated_data_);
    }
    const model::Data& solved_data = torque_mode_ ? data_ : integrated_data_;
    plan_.apply(controller_, time);
    if (visual_) {
      visual_->update(time, simulation_, solved_data);
      if (visual_walk_) {
        visual_walk_->update(time, data_.p_world_com, *visual_, *walk_);
      }
    }
    if (walk_) {
      walk_->apply(controller_, time, data_, solved_data);
      simulation_.setExternalForce(torso_body_, walk_->pushAt(time));
    }
    const Clock::time_point start = Clock::now();
    const wbc::Command& command = controller_.tick(measured_, time);
    const double tick_us = microseconds(Clock::now() - start);
    const sim::FloorContacts contacts = measure(tick, time, tick_us);
    if (visual_) {
      visual_->moveTarget(time + scenario_.control_period, simulation_);
    }
    if (!fell_) {
      const sim::HoldResult held = hold(command);
      metrics_.addTorqueRatio(held.max_torque_ratio);
      diverged_ = held.status != sim::StepStatus::kOk;
    }
    if (recorder_) {
      recorder_->step(time + scenario_.control_period, simulation_);
    }
    if (log != nullptr) {
      fillExtra(command, tick_us);
      const Eigen::VectorXd& tau =
          torque_mode_ ? torque_.appliedTorque() : position_.firstStepTorque();
      log->write(
          {time, measured_.q, measured_.v, tau, data_.p_world_com, contacts, last_margin_, extra_});
    }
    return !fell_ && !diverged_;
  }

  // Final task errors, on the simulator's last state.
  void finish() {
    if (recorder_ && !recorder_->finish(simulation_, recorder_error_)) {
      recorder_.reset();
    }
    simulation_.state(measured_.q, measured_.v);
    updateMeasuredModel();
    for (int i = 0; i < static_cast<int>(kTasks.size()); ++i) {
      wbc::Task& task = taskAt(controller_, i);
      if (controller_.gains(task).weights.maxCoeff() <= 0.0) {
        continue;
      }
      task.update(module_.model, data_, measured_.q, measured_.v);
      const auto [error, rotation] = errorNorms(task, kTasks[i].frame);
      task_errors_.push_back({kTasks[i].name, error,
                              kTasks[i].frame ? std::optional<double>(rotation) : std::nullopt});
    }
  }

  [[nodiscard]] RunSummary summarize(int ticks, double wall_time_s) const {
    RunSummary summary;
    summary.scenario = scenario_.file;
    summary.robot = module_.name;
    summary.mode = scenario_.mode;
    summary.fell = fell_;
    summary.diverged = diverged_;
    summary.control_ticks = ticks;
    summary.sim_time_s = ticks * scenario_.control_period;
    summary.wall_time_s = wall_time_s;
    summary.realtime_factor = summary.sim_time_s / std::max(wall_time_s, 1e-9);
    summary.tick_us = metrics_.tickTimes();
    summary.com_drift_m = metrics_.comDrift();
    summary.min_zmp_margin_m = metrics_.minZmpMargin();
    summary.max_torque_ratio = metrics_.maxTorqueRatio();
    summary.max_joint_limit_violation_rad = metrics_.maxJointLimitViolation();
    summary.qp_failures = controller_.qpFailures();
    summary.tasks = task_errors_;
    if (sway_samples_ > 0) {
      summary.com_rms_error_m = std::sqrt(sway_squared_error_ / sway_samples_);
    }
    summary.reach = reach_errors_;
    summary.max_contact_force_step_n = max_force_step_;
    summary.contact_ramp_step_n = contact_ramp_step_;
    if (walk_) {
      summary.walk = walk_metrics_->result(walk_->generator().steps(), walk_->mpcFailures());
      summary.walk->reanchorings = walk_->reanchorings();
    }
    if (visual_) {
      summary.visual = visual_->result();
    }
    if (visual_walk_) {
      summary.mission = visual_walk_->result();
    }
    summary.failures = failures(summary);
    summary.success = summary.failures.empty();
    return summary;
  }

 private:
  void updateMeasuredModel() {
    model::forwardKinematics(module_.model, data_, measured_.q, measured_.v);
    model::centerOfMass(module_.model, data_);
  }

  // The user-facing figures of the tick, on the simulator's state (whose kinematics data_
  // holds): CoM, ZMP, fall, contact force steps, CoM tracking and reach errors.
  sim::FloorContacts measure(int tick, double time, double tick_us) {
    sim::FloorContacts contacts = sensor_.measure(simulation_);
    last_margin_ = zmpMargin(module_, data_, contacts);
    metrics_.addTick(time, measured_.q, data_.p_world_com, last_margin_, tick_us);
    if (tick == 0) {
      com_height0_ = data_.p_world_com.z();
    }
    // From settle_time: the robot is placed on the floor unloaded, and its first contact
    // transient is the physics', not the controller's.
    if (time > scenario_.criteria.settle_time) {
      max_force_step_ =
          std::max({max_force_step_, std::abs(contacts.left.normalForce() - previous_fz_[0]),
                    std::abs(contacts.right.normalForce() - previous_fz_[1])});
    }
    previous_fz_ = {contacts.left.normalForce(), contacts.right.normalForce()};
    fell_ = data_.p_world_com.z() < scenario_.criteria.fall_com_height_ratio * com_height0_ ||
            contacts.other_contacts > 0;
    if (plan_.swaying(time)) {
      sway_squared_error_ += (data_.p_world_com - plan_.comReference()).squaredNorm();
      ++sway_samples_;
    }
    measureReach(time);
    if (visual_) {
      visual_->measure(time, simulation_, data_);
    }
    if (walk_) {
      const std::array<Eigen::Vector2d, 2> soles{
          model::framePlacement(module_.model, data_, module_.left_foot.frame).p.head<2>(),
          model::framePlacement(module_.model, data_, module_.right_foot.frame).p.head<2>()};
      // The torso's yaw: its task follows the heading, while the pelvis swings with the steps.
      const Eigen::Matrix3d& R = model::framePlacement(module_.model, data_, module_.torso).R;
      walk_metrics_->addTick(time, std::atan2(R(1, 0), R(0, 0)), data_.p_world_com, soles,
                             {walk_->plannedContact(0), walk_->plannedContact(1)});
    }
    return contacts;
  }

  void measureReach(double time) {
    const std::vector<ReachCheckpoint>& checkpoints = plan_.reachCheckpoints();
    const std::size_t next = reach_errors_.size();
    if (next >= checkpoints.size() || time + 1e-9 < checkpoints[next].time) {
      return;
    }
    const int frame =
        scenario_.tasks.reach->hand == wbc::Foot::kLeft ? module_.left_hand : module_.right_hand;
    const model::SE3 X = model::framePlacement(module_.model, data_, frame);
    const model::SE3& target = checkpoints[next].X_world_target;
    const Eigen::AngleAxisd rotation(X.R * target.R.transpose());
    reach_errors_.push_back({time, (X.p - target.p).norm(), std::abs(rotation.angle())});
  }

  sim::HoldResult hold(const wbc::Command& command) {
    const int steps = scenario_.stepsPerTick();
    if (torque_mode_) {
      return torque_.hold(simulation_, command.tau, steps);
    }
    if (scenario_.feedforward_torque) {
      return position_.hold(simulation_, command.q_desired, command.v_desired, command.tau, steps);
    }
    return position_.hold(simulation_, command.q_desired, command.v_desired, steps);
  }

  void fillExtra(const wbc::Command& command, double tick_us) {
    int k = 0;
    extra_.head<3>() = controller_.com().referencePosition();
    k += 3;
    for (int i = 0; i < static_cast<int>(kTasks.size()); ++i) {
      const auto [error, rotation] = errorNorms(taskAt(controller_, i), kTasks[i].frame);
      extra_[k++] = error;
      if (kTasks[i].frame) {
        extra_[k++] = rotation;
      }
    }
    const wbc::WholeBodyQp& qp = controller_.qp();
    extra_[k++] = qp.contactWrench(0)[2];
    extra_[k++] = qp.contactWrench(1)[2];
    // The ZMP of the QP's contact wrenches on the controller's model (floor at z = 0).
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (int c = 0; c < 2; ++c) {
      const model::Vector6d wrench = qp.contactWrench(c);
      const int frame = c == 0 ? module_.left_foot.frame : module_.right_foot.frame;
      const Eigen::Vector3d p = model::framePlacement(module_.model, controller_.data(), frame).p;
      force += wrench.head<3>();
      moment += wrench.tail<3>() + p.cross(Eigen::Vector3d(wrench.head<3>()));
    }
    const bool loaded = force.z() > sim::FootContactSensor::kMinNormalForce;
    extra_[k++] = loaded ? -moment.y() / force.z() : 0.0;
    extra_[k++] = loaded ? moment.x() / force.z() : 0.0;
    extra_[k++] = command.fallback ? 1.0 : 0.0;
    extra_[k++] = tick_us;
    for (const int frame : {module_.right_hand, module_.left_hand}) {
      extra_.segment<3>(k) = model::framePlacement(module_.model, data_, frame).p;
      k += 3;
    }
    for (const wbc::Foot foot : {wbc::Foot::kLeft, wbc::Foot::kRight}) {
      extra_.segment<3>(k) = controller_.foot(foot).reference().p;
      k += 3;
    }
    for (const int frame : {module_.left_foot.frame, module_.right_foot.frame}) {
      extra_.segment<3>(k) = model::framePlacement(module_.model, data_, frame).p;
      k += 3;
    }
    const Eigen::VectorXd& q_model = controller_.integratedConfiguration();
    extra_.segment<7>(k) = q_model.head<7>();
    k += 7;
    const Eigen::Index joints = module_.model.nq - 7;
    extra_[k++] = (measured_.q.tail(joints) - q_model.tail(joints)).cwiseAbs().maxCoeff();
    extra_[k++] = walk_ ? walk_->dcmDivergence() : 0.0;
    if (visual_) {
      const Eigen::Index coupling = visual_walk_ ? visual_walk_->logRow().size() : 0;
      extra_.segment(extra_.size() - coupling - visual_->logRow().size(),
                     visual_->logRow().size()) = visual_->logRow();
    }
    if (visual_walk_) {
      extra_.tail(visual_walk_->logRow().size()) = visual_walk_->logRow();
    }
  }

  std::vector<std::string> failures(const RunSummary& summary) const {
    const Criteria& criteria = scenario_.criteria;
    std::vector<std::string> out;
    if (summary.fell) {
      out.push_back("fell at t = " + seconds(summary.sim_time_s));
    }
    if (summary.diverged) {
      out.push_back("the physics diverged at t = " + seconds(summary.sim_time_s));
    }
    if (summary.walk) {
      walkFailures(*summary.walk, out);
    }
    // A walk moves the CoM on purpose: the drift criterion is a standing one.
    if (!summary.walk && summary.com_drift_m > criteria.max_com_drift) {
      out.push_back("CoM drift " + millimetres(summary.com_drift_m) + " > " +
                    millimetres(criteria.max_com_drift));
    }
    if (summary.min_zmp_margin_m.value_or(-kInfinity) < criteria.min_zmp_margin) {
      out.push_back("min ZMP margin " +
                    (summary.min_zmp_margin_m ? millimetres(*summary.min_zmp_margin_m)
                                              : std::string("undefined")) +
                    " < " + millimetres(criteria.min_zmp_margin));
    }
    if (summary.qp_failures > criteria.max_qp_failures) {
      out.push_back(std::to_string(summary.qp_failures) + " QP failures > " +
                    std::to_string(criteria.max_qp_failures));
    }
    if (summary.com_rms_error_m.value_or(0.0) > criteria.max_com_rms_error) {
      out.push_back("CoM RMS tracking error " + millimetres(*summary.com_rms_error_m) + " > " +
                    millimetres(criteria.max_com_rms_error));
    }
    reachFailures(summary, out);
    if (!recorder_error_.empty()) {
      out.push_back(recorder_error_);
    }
    if (summary.visual) {
      visual_->failures(*summary.visual, out);
    }
    if (summary.max_contact_force_step_n >
        summary.contact_ramp_step_n + criteria.force_jump_tolerance) {
      std::ostringstream what;
      what << "contact force step " << summary.max_contact_force_step_n << " N per tick > ramp "
           << summary.contact_ramp_step_n << " N + tolerance " << criteria.force_jump_tolerance
           << " N";
      out.push_back(what.str());
    }
    return out;
  }

  void walkFailures(const WalkResult& walk, std::vector<std::string>& out) const {
    const Criteria& criteria = scenario_.criteria;
    constexpr const char* kAxes[3] = {"vx", "vy", "yaw rate"};
    for (std::size_t i = 0; i < walk.segments.size(); ++i) {
      const WalkSegmentResult& segment = walk.segments[i];
      if (!segment.measured) {
        continue;
      }
      for (int axis = 0; axis < 3; ++axis) {
        const double reference = segment.reference[axis];
        if (std::abs(reference) < 1e-9) {
          continue;
        }
        const double error = std::abs(segment.mean_velocity[axis] - reference);
        if (error > criteria.max_velocity_error_ratio * std::abs(reference)) {
          std::ostringstream what;
          what << "segment " << i + 1 << ": mean " << kAxes[axis] << " "
               << segment.mean_velocity[axis] << " vs reference " << reference << " (error > "
               << criteria.max_velocity_error_ratio * 100.0 << " %)";
          out.push_back(what.str());
        }
      }
    }
    if (walk.max_foot_slip_m > criteria.max_foot_slip) {
      out.push_back("foot slip " + millimetres(walk.max_foot_slip_m) + " > " +
                    millimetres(criteria.max_foot_slip));
    }
    if (walk.final_com_offset_m > criteria.max_final_com_offset) {
      out.push_back("final CoM offset from the feet centre " +
                    millimetres(walk.final_com_offset_m) + " > " +
                    millimetres(criteria.max_final_com_offset));
    }
    if (walk.mpc_failures > 0) {
      out.push_back(std::to_string(walk.mpc_failures) + " MPC failures");
    }
  }

  void reachFailures(const RunSummary& summary, std::vector<std::string>& out) const {
    const Criteria& criteria = scenario_.criteria;
    const std::size_t planned = plan_.reachCheckpoints().size();
    if (summary.reach.size() < planned && !summary.fell && !summary.diverged) {
      out.push_back("only " + std::to_string(summary.reach.size()) + " of " +
                    std::to_string(planned) + " reach targets ended within the duration");
    }
    for (std::size_t i = 0; i < summary.reach.size(); ++i) {
      const ReachError& reach = summary.reach[i];
      if (reach.position_error_m > criteria.max_reach_position_error ||
          reach.orientation_error_rad > criteria.max_reach_orientation_error) {
        std::ostringstream what;
        what << "reach target " << i + 1 << ": error " << reach.position_error_m * 1e3 << " mm, "
             << reach.orientation_error_rad * 180.0 / std::numbers::pi << " deg";
        out.push_back(what.str());
      }
    }
  }

  const Scenario& scenario_;
  const bool torque_mode_;  // else position mode
  const model::RobotModule& module_;
  sim::Simulation& simulation_;
  wbc::WholeBodyController controller_;
  ReferencePlan plan_;
  std::optional<WalkPlan> walk_;
  std::optional<WalkMetrics> walk_metrics_;
  std::unique_ptr<VisualServo> visual_;
  std::optional<VisualWalk> visual_walk_;
  std::unique_ptr<RunRecorder> recorder_;
  std::string recorder_error_;
  int torso_body_ = 0;
  sim::PositionControl position_;
  sim::TorqueControl torque_;
  sim::FootContactSensor sensor_;
  model::Data data_;             // kinematics of the measured state
  model::Data integrated_data_;  // kinematics of the controller's integrated state
  RunMetrics metrics_;
  wbc::RobotState measured_;
  Eigen::VectorXd extra_;  // the log's controller columns
  std::optional<double> last_margin_;
  std::array<double, 2> previous_fz_{0.0, 0.0};
  double max_force_step_ = 0.0;
  double contact_ramp_step_ = 0.0;
  double sway_squared_error_ = 0.0;
  int sway_samples_ = 0;
  std::vector<ReachError> reach_errors_;
  std::vector<TaskError> task_errors_;
  double com_height0_ = 0.0;
  bool fell_ = false;
  bool diverged_ = false;
};

}  // namespace

std::vector<std::string> ScenarioRunner::logColumns() const {
  return extraColumns(scenario_);
}

ScenarioRunner::ScenarioRunner(const Scenario& scenario)
    : scenario_(scenario),
      module_(loadModule(scenario)),
      scene_mjcf_(sim::writeSceneMjcf(module_, sceneOptions(scenario, module_))),
      simulation_(scene_mjcf_, "MuJoCo scene generated from " + module_.file) {
  if (scenario.controller.mode == wbc::ControlMode::kPosition) {
    checkPdStability();
  }
}

void ScenarioRunner::checkPdStability() const {
  const model::Model& model = module_.model;
  model::Data data(model);
  model::forwardKinematics(model, data, module_.half_sitting, Eigen::VectorXd::Zero(model.nv));
  model::crba(model, data);
  const Eigen::VectorXd joint_inertia = data.M.diagonal().tail(model.njoints());
  const sim::PositionServo servo(module_);
  const double h = scenario_.physics.timestep;
  if (const std::optional<int> joint = servo.firstUnstableJoint(joint_inertia, h)) {
    std::ostringstream what;
    what << "explicit PD is unstable at physics.timestep " << h << " s: joint inertia "
         << joint_inertia[*joint] << " kg m^2 must exceed h*kd/2 + h^2*kp/4 = "
         << h * servo.kd()[*joint] / 2.0 + h * h * servo.kp()[*joint] / 4.0
         << " (raise the armature, lower the gains or the timestep)";
    throw config::LoadError(module_.file, "joints." + model.joint_names[*joint + 1], what.str());
  }
}

RunSummary ScenarioRunner::run(RunLog* log, const Progress& progress) {
  const int ticks = static_cast<int>(std::lround(scenario_.duration / scenario_.control_period));
  ControlLoop loop(scenario_, module_, simulation_, ticks);
  const Clock::time_point start = Clock::now();
  int done = 0;
  bool going = true;
  while (going && done < ticks) {
    going = loop.tick(done, log);
    if (progress) {
      progress(done * scenario_.control_period);
    }
    ++done;
  }
  loop.finish();
  return loop.summarize(done, std::chrono::duration<double>(Clock::now() - start).count());
}

}  // namespace servowalk::app
