#include "servowalk/app/scenario_runner.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "servowalk/app/run_metrics.hpp"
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

// The workspace and the state of one standing run, allocated before the first tick.
class StandingLoop {
 public:
  StandingLoop(const Scenario& scenario, const model::RobotModule& module,
               sim::Simulation& simulation, int ticks)
      : scenario_(scenario),
        module_(module),
        simulation_(simulation),
        control_(module),
        sensor_(simulation, module.model.frames[module.left_foot.frame].body,
                module.model.frames[module.right_foot.frame].body),
        data_(module.model),
        metrics_(module.model, scenario.criteria, ticks),
        q0_(sim::halfSittingOnFloor(module)),
        q_(module.model.nq),
        v_(module.model.nv),
        q_ref_(q0_.tail(module.model.njoints())),
        v_ref_(Eigen::VectorXd::Zero(module.model.njoints())) {
    simulation_.setState(q0_, Eigen::VectorXd::Zero(module.model.nv));
  }

  // One control tick, its log row and the physics steps up to the next tick; false once the
  // robot fell or the physics diverged.
  bool tick(int tick, RunLog* log) {
    const double time = tick * scenario_.control_period;
    const double tick_us = controlTick();
    const sim::FloorContacts contacts = sensor_.measure(simulation_);
    const std::optional<double> margin = zmpMargin(module_, data_, contacts);
    metrics_.addTick(time, q_, data_.p_world_com, margin, tick_us);
    if (tick == 0) {
      com_height0_ = data_.p_world_com.z();
    }
    fell_ = data_.p_world_com.z() < scenario_.criteria.fall_com_height_ratio * com_height0_ ||
            contacts.other_contacts > 0;
    if (!fell_) {
      const sim::HoldResult held =
          control_.hold(simulation_, q_ref_, v_ref_, scenario_.stepsPerTick());
      metrics_.addTorqueRatio(held.max_torque_ratio);
      diverged_ = held.status != sim::StepStatus::kOk;
    }
    if (log != nullptr) {
      log->write({time, q_, v_, control_.firstStepTorque(), data_.p_world_com, contacts, margin});
    }
    return !fell_ && !diverged_;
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
    summary.failures = failures(summary);
    summary.success = summary.failures.empty();
    return summary;
  }

 private:
  // The controller's share of a tick: read the state, update the model, command the posture.
  // Returns its duration, µs.
  double controlTick() {
    const Clock::time_point start = Clock::now();
    simulation_.state(q_, v_);
    model::forwardKinematics(module_.model, data_, q_, v_);
    model::centerOfMass(module_.model, data_);
    q_ref_ = q0_.tail(module_.model.njoints());
    return microseconds(Clock::now() - start);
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
    if (summary.com_drift_m > criteria.max_com_drift) {
      out.push_back("CoM drift " + millimetres(summary.com_drift_m) + " > " +
                    millimetres(criteria.max_com_drift));
    }
    if (summary.min_zmp_margin_m.value_or(-kInfinity) < criteria.min_zmp_margin) {
      out.push_back("min ZMP margin " +
                    (summary.min_zmp_margin_m ? millimetres(*summary.min_zmp_margin_m)
                                              : std::string("undefined")) +
                    " < " + millimetres(criteria.min_zmp_margin));
    }
    return out;
  }

  const Scenario& scenario_;
  const model::RobotModule& module_;
  sim::Simulation& simulation_;
  sim::PositionControl control_;
  sim::FootContactSensor sensor_;
  model::Data data_;
  RunMetrics metrics_;
  Eigen::VectorXd q0_;  // initial configuration, soles on the floor
  Eigen::VectorXd q_;   // state measured at the tick
  Eigen::VectorXd v_;
  Eigen::VectorXd q_ref_;  // joint position targets, held between ticks
  Eigen::VectorXd v_ref_;
  double com_height0_ = 0.0;
  bool fell_ = false;
  bool diverged_ = false;
};

}  // namespace

ScenarioRunner::ScenarioRunner(const Scenario& scenario)
    : scenario_(scenario),
      module_(model::loadRobotModule(scenario.robot_module)),
      scene_mjcf_(sim::writeSceneMjcf(module_, scenario.physics)),
      simulation_(scene_mjcf_, "MuJoCo scene generated from " + module_.file) {
  checkPdStability();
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
  StandingLoop loop(scenario_, module_, simulation_, ticks);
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
  return loop.summarize(done, std::chrono::duration<double>(Clock::now() - start).count());
}

}  // namespace servowalk::app
