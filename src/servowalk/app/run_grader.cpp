#include "servowalk/app/run_grader.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "servowalk/model/frames.hpp"
#include "servowalk/model/yaw.hpp"
#include "servowalk/sim/support_polygon.hpp"
#include "servowalk/wbc/controller.hpp"

namespace servowalk::app {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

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

std::optional<double> marginOfZmp(const model::RobotModule& module, const model::Data& data,
                                  const sim::FloorContacts& contacts) {
  const sim::SupportPolygon polygon = supportPolygon(module, data, contacts);
  if (!contacts.zmp_valid || polygon.empty()) {
    return std::nullopt;
  }
  return polygon.signedDistance(contacts.p_world_zmp);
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

// The controller's tasks as the summary names them.
struct NamedTask {
  const char* name;
  bool frame;  // a FramePoseTask: translation and rotation errors apart
};
constexpr std::array<NamedTask, 8> kTasks{{{"posture", false},
                                           {"com", false},
                                           {"left_foot", true},
                                           {"right_foot", true},
                                           {"torso", true},
                                           {"pelvis", true},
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
      return controller.pelvis();
    case 6:
      return controller.leftHand();
    default:
      return controller.rightHand();
  }
}

}  // namespace

RunGrader::RunGrader(const Scenario& scenario, const model::RobotModule& module,
                     const model::Model& simulated, const sim::Simulation& simulation,
                     const ReferencePlan& plan, const control::VisualWalkingController& controller,
                     const WalkScript* walk, int ticks)
    : scenario_(scenario),
      module_(module),
      plan_(plan),
      controller_(controller),
      simulation_(simulation),
      sensor_(simulation, module.model.frames[module.left_foot.frame].body,
              module.model.frames[module.right_foot.frame].body),
      metrics_(module.model, scenario.criteria, ticks) {
  if (walk != nullptr) {
    const Walk& script = *scenario.tasks.walk;
    std::vector<double> starts;
    starts.reserve(script.segments.size());
    for (int i = 0; i < static_cast<int>(script.segments.size()); ++i) {
      starts.push_back(walk->segmentStart(i));
    }
    const double step_time = scenario.controller.walking->step_time;
    const int max_stances = 2 * static_cast<int>(scenario.duration / step_time) + 8;
    walk_metrics_.emplace(script, starts, max_stances);
  }
  const double weight = simulated.totalMass() * simulated.gravity.norm();
  const wbc::ControllerSettings& whole_body = scenario.controller.whole_body;
  contact_ramp_step_ =
      wbc::kLeavingForceBound * weight * whole_body.dt / whole_body.contact_ramp_time;
  // One per reach target (the plan's checkpoints are built when it starts, after this).
  reach_errors_.reserve(scenario.tasks.reach ? scenario.tasks.reach->targets.size() : 0);
}

void RunGrader::measure(int tick, double t, const wbc::RobotState& state, const model::Data& data,
                        double tick_us) {
  contacts_ = sensor_.measure(simulation_);
  zmp_margin_ = marginOfZmp(module_, data, contacts_);
  metrics_.addTick(t, state.q, data.p_world_com, zmp_margin_, tick_us);
  if (tick == 0) {
    com_height0_ = data.p_world_com.z();
  }
  // From settle_time: the robot is placed on the floor unloaded, and its first contact
  // transient is the physics', not the controller's.
  if (t > scenario_.criteria.settle_time) {
    max_force_step_ =
        std::max({max_force_step_, std::abs(contacts_.left.normalForce() - previous_fz_[0]),
                  std::abs(contacts_.right.normalForce() - previous_fz_[1])});
  }
  previous_fz_ = {contacts_.left.normalForce(), contacts_.right.normalForce()};
  fell_ = data.p_world_com.z() < scenario_.criteria.fall_com_height_ratio * com_height0_ ||
          contacts_.other_contacts > 0;
  if (plan_.swaying(t)) {
    sway_squared_error_ += (data.p_world_com - plan_.comReference()).squaredNorm();
    ++sway_samples_;
  }
  const Eigen::Vector2d com = data.p_world_com.head<2>();
  if (previous_com_) {
    path_length_ += (com - *previous_com_).norm();
  }
  previous_com_ = com;
  measureReach(t, data);
  if (walk_metrics_) {
    const std::array<Eigen::Vector2d, 2> soles{
        model::framePlacement(module_.model, data, module_.left_foot.frame).p.head<2>(),
        model::framePlacement(module_.model, data, module_.right_foot.frame).p.head<2>()};
    // The torso's yaw: its task follows the heading, while the pelvis may swing with the steps.
    const Eigen::Matrix3d& R = model::framePlacement(module_.model, data, module_.torso).R;
    const control::WalkingBridge& walk = *controller_.walking();
    walk_metrics_->addTick(t, model::yawOf(R), data.p_world_com, soles,
                           {walk.plannedContact(0), walk.plannedContact(1)});
  }
}

void RunGrader::measureEstimate(const wbc::RobotState& estimate, const sim::BaseTruth& truth) {
  const Eigen::Quaterniond quat_world_base(estimate.q.segment<4>(3));
  const double position = (estimate.q.head<3>() - truth.p_world_base).norm();
  const double orientation = quat_world_base.angularDistance(truth.quat_world_base);
  const double velocity =
      (quat_world_base * Eigen::Vector3d(estimate.v.head<3>()) - truth.v_world_base).norm();
  EstimationResult& result = estimation_ ? *estimation_ : estimation_.emplace();
  result.max_position_error_m = std::max(result.max_position_error_m, position);
  result.max_orientation_error_rad = std::max(result.max_orientation_error_rad, orientation);
  result.max_velocity_error_m_s = std::max(result.max_velocity_error_m_s, velocity);
  estimation_squared_sum_ += position * position;
  ++estimation_samples_;
  result.rms_position_error_m = std::sqrt(estimation_squared_sum_ / estimation_samples_);
}

void RunGrader::measureReach(double t, const model::Data& data) {
  const std::vector<ReachCheckpoint>& checkpoints = plan_.reachCheckpoints();
  const std::size_t next = reach_errors_.size();
  if (next >= checkpoints.size() || t + 1e-9 < checkpoints[next].time) {
    return;
  }
  const int frame =
      scenario_.tasks.reach->hand == wbc::Foot::kLeft ? module_.left_hand : module_.right_hand;
  const model::SE3 X = model::framePlacement(module_.model, data, frame);
  const model::SE3& target = checkpoints[next].X_world_target;
  const Eigen::AngleAxisd rotation(X.R * target.R.transpose());
  reach_errors_.push_back({t, (X.p - target.p).norm(), std::abs(rotation.angle())});
}

void RunGrader::addHold(double max_torque_ratio, bool diverged) {
  metrics_.addTorqueRatio(max_torque_ratio);
  diverged_ = diverged;
}

void RunGrader::finish(control::VisualWalkingController& controller, const wbc::RobotState& state,
                       const model::Data& data) {
  wbc::WholeBodyController& whole_body = controller.wholeBody();
  for (int i = 0; i < static_cast<int>(kTasks.size()); ++i) {
    wbc::Task& task = taskAt(whole_body, i);
    if (whole_body.gains(task).weights.maxCoeff() <= 0.0) {
      continue;
    }
    task.update(module_.model, data, state.q, state.v);
    const Eigen::VectorXd& e = task.error();
    const bool frame = kTasks[i].frame;
    task_errors_.push_back({kTasks[i].name, frame ? e.head<3>().norm() : e.norm(),
                            frame ? std::optional<double>(e.tail<3>().norm()) : std::nullopt});
  }
}

void RunGrader::fill(RunSummary& summary) const {
  summary.fell = fell_;
  summary.diverged = diverged_;
  summary.tick_us = metrics_.tickTimes();
  summary.com_drift_m = metrics_.comDrift();
  summary.min_zmp_margin_m = metrics_.minZmpMargin();
  summary.max_torque_ratio = metrics_.maxTorqueRatio();
  summary.max_joint_limit_violation_rad = metrics_.maxJointLimitViolation();
  summary.tasks = task_errors_;
  if (sway_samples_ > 0) {
    summary.com_rms_error_m = std::sqrt(sway_squared_error_ / sway_samples_);
  }
  summary.reach = reach_errors_;
  summary.max_contact_force_step_n = max_force_step_;
  summary.contact_ramp_step_n = contact_ramp_step_;
  if (const control::WalkingBridge* walk = controller_.walking()) {
    summary.walk = walk_metrics_->result(walk->generator().steps(), walk->mpcFailures());
    summary.walk->reanchorings = walk->reanchorings();
    if (const control::Stabilizer* stabilizer = controller_.stabilizer()) {
      summary.walk->stabilizer_failures = stabilizer->distributionFailures();
    }
  }
  if (const control::CouplingSupervisor* coupling = controller_.coupling()) {
    summary.mission = MissionResult{path_length_, coupling->walkingTime(), coupling->searchTurn(),
                                    coupling->scanTravel()};
  }
  summary.estimation = estimation_;
}

std::vector<std::string> RunGrader::failures(const RunSummary& summary,
                                             const std::vector<std::string>& visual_failures,
                                             const std::string& recorder_error) const {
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
  if (!recorder_error.empty()) {
    out.push_back(recorder_error);
  }
  out.insert(out.end(), visual_failures.begin(), visual_failures.end());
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

void RunGrader::walkFailures(const WalkResult& walk, std::vector<std::string>& out) const {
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
    out.push_back("final CoM offset from the feet centre " + millimetres(walk.final_com_offset_m) +
                  " > " + millimetres(criteria.max_final_com_offset));
  }
  if (walk.mpc_failures > 0) {
    out.push_back(std::to_string(walk.mpc_failures) + " MPC failures");
  }
}

void RunGrader::reachFailures(const RunSummary& summary, std::vector<std::string>& out) const {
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

}  // namespace servowalk::app
