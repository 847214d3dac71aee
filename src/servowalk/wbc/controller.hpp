#pragma once

#include <array>
#include <memory>
#include <set>
#include <string>

#include "servowalk/model/data.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/wbc/com_task.hpp"
#include "servowalk/wbc/frame_pose_task.hpp"
#include "servowalk/wbc/posture_task.hpp"
#include "servowalk/wbc/robot_state.hpp"
#include "servowalk/wbc/whole_body_qp.hpp"

namespace servowalk::wbc {

// Stiffness (1/s^2) and weight of one of the controller's tasks; damping is critical.
struct TaskSetting {
  double stiffness = 0.0;
  double weight = 0.0;
};

// A leaving contact's normal-force bound at the start of its ramp out, in robot weights (m g):
// the CoM's deceleration onto that foot may ask more than the weight. A landing one's rises to 1.
inline constexpr double kLeavingForceBound = 1.5;

// Settings of the whole-body controller. Defaults follow mc_rtc's.
struct ControllerSettings {
  double dt = 0.005;  // control period, s
  ControlMode mode = ControlMode::kPosition;
  // s for a landing contact's normal-force bound to rise from 0 to m g, and a leaving one's to
  // fall from kLeavingForceBound m g to 0
  double contact_ramp_time = 0.1;
  double fallback_time = 0.1;  // s, time constant of the damped stop after a QP failure
  // Torque mode: the share of the module's PD gains in the joint impedance the drives run
  // around the integrated state (Command::stiffness, Command::damping).
  double torque_feedback_ratio = 0.05;
  // Position mode: the share of the measured - integrated floating-base pose and velocity
  // removed from the integrated state at each tick (0: open loop on the integrated state, as
  // mc_rtc drives HRP-4; 1: the base is the measured one). Joints always stay integrated.
  double base_correction = 0.0;
  TaskSetting posture{1.0, 10.0};
  TaskSetting com{1000.0, 1000.0};
  TaskSetting foot{2000.0, 500.0};
  TaskSetting torso{10.0, 100.0};  // orientation only
  // The floating base's orientation (its root link's frame): without it a light posture task
  // lets the pelvis pitch and roll with the steps while the torso task keeps the chest upright.
  TaskSetting pelvis{10.0, 100.0};
  TaskSetting hand{100.0, 0.0};  // weight 0: hands free until a scenario drives them
  WholeBodyQp::Settings qp;
};

// Gives the tasks the robot module's own gains (model::RobotModule::task_gains, the module's
// `controller` key), but those named in `kept` ("TASK.stiffness", "TASK.weight"): the caller's.
// The controllers take their settings as given: call this first for the module's to apply.
void applyModuleTaskGains(const model::RobotModule& robot, const std::set<std::string>& kept,
                          ControllerSettings& settings);

// The feet of a biped, indexing its two contact surfaces.
enum class Foot { kLeft = 0, kRight = 1 };

// The acceleration-resolved whole-body controller: reads a RobotState, runs the QP of
// WholeBodyQp with posture, CoM, feet, torso, pelvis and hand tasks on its own model, integrates q̈
// and writes a Command. It holds no simulator type. Nothing allocates in tick().
class WholeBodyController {
 public:
  WholeBodyController(const model::RobotModule& robot, const ControllerSettings& settings);

  // Starts from a measured state with both feet in contact: the integrated state becomes
  // `measured`, the CoM, feet, torso, pelvis and hand references the current ones, and the posture
  // reference the robot module's half-sitting.
  void reset(const RobotState& measured, double t);
  // The kinematics and dynamics of the state the next tick's QP solves at (the measured state
  // in torque mode, the integrated one in position mode), computed into data() so that task
  // references can be set from them; that tick reuses them. With a base correction, which moves
  // the state first, only the kinematics and the CoM are computed here, the tick computes the
  // rest. `measured` must be the one that tick is given.
  const model::Data& prepare(const RobotState& measured);
  // One control tick at time t (s).
  const Command& tick(const RobotState& measured, double t);

  // Starts ramping a foot's contact in (its force bound grows from 0) or out (the bound falls
  // to 0 over the ramp time, then the surface is released).
  void addContact(Foot foot, double t);
  void removeContact(Foot foot, double t);
  [[nodiscard]] bool inContact(Foot foot) const;

  [[nodiscard]] PostureTask& posture() { return *posture_; }
  [[nodiscard]] ComTask& com() { return *com_; }
  [[nodiscard]] FramePoseTask& foot(Foot foot) { return *feet_[static_cast<int>(foot)]; }
  [[nodiscard]] FramePoseTask& torso() { return *torso_; }
  // Orientation of the floating base's root link (world frame).
  [[nodiscard]] FramePoseTask& pelvis() { return *pelvis_; }
  [[nodiscard]] FramePoseTask& rightHand() { return *hands_[1]; }
  [[nodiscard]] FramePoseTask& leftHand() { return *hands_[0]; }
  // Gains of a task added to the QP (by the controller or by the caller through qp()).
  [[nodiscard]] TaskGains& gains(const Task& task);
  [[nodiscard]] WholeBodyQp& qp() { return qp_; }
  [[nodiscard]] const WholeBodyQp& qp() const { return qp_; }

  [[nodiscard]] const ControllerSettings& settings() const { return settings_; }
  [[nodiscard]] const model::Model& model() const { return model_; }
  // Kinematics and dynamics of the state the last tick solved at.
  [[nodiscard]] const model::Data& data() const { return data_; }
  [[nodiscard]] const Eigen::VectorXd& integratedConfiguration() const { return q_; }
  // Position mode: the share of the measured − integrated floating base removed at each tick
  // from now on (ControllerSettings::base_correction).
  void setBaseCorrection(double share) { settings_.base_correction = share; }
  [[nodiscard]] const Eigen::VectorXd& integratedVelocity() const { return v_; }
  // The joint-space acceleration q̈ (nv) the last tick integrated: the QP's, or the damped stop
  // of a fallback.
  [[nodiscard]] const Eigen::VectorXd& acceleration() const { return qdd_; }
  [[nodiscard]] const Command& command() const { return command_; }
  [[nodiscard]] int qpFailures() const { return qp_failures_; }
  [[nodiscard]] qp::Status lastStatus() const { return last_status_; }

 private:
  struct ContactRamp {
    enum class Phase { kOff, kRampIn, kOn, kRampOut } phase = Phase::kOff;
    double start = 0.0;
  };

  void updateContacts(double t);
  void updateKinematics(const Eigen::VectorXd& q, const Eigen::VectorXd& v);
  void integrate(const Eigen::VectorXd& qdd);
  // Whether it moved the integrated floating base.
  bool correctBase(const RobotState& measured);
  void writeCommand(bool fallback);

  const model::RobotModule& robot_;
  model::Model model_;
  ControllerSettings settings_;
  model::Data data_;
  std::unique_ptr<PostureTask> posture_;
  std::unique_ptr<ComTask> com_;
  std::array<std::unique_ptr<FramePoseTask>, 2> feet_;
  std::unique_ptr<FramePoseTask> torso_;
  std::unique_ptr<FramePoseTask> pelvis_;
  std::array<std::unique_ptr<FramePoseTask>, 2> hands_;
  WholeBodyQp qp_;
  std::array<ContactRamp, 2> ramps_;
  // N: a landing foot's bound grows to the robot's weight over the ramp, so that its load rises
  // no faster than the weight per ramp time; a leaving foot's falls from kLeavingForceBound
  // times the weight.
  double landing_normal_force_;
  double leaving_normal_force_;
  // The share of the QP's ankle-torque cost: 1 while a contact lands, fading in over a ramp
  // time while one leaves and out over one after, so that the split changes as smoothly as
  // the contacts.
  double zmp_distribution_ = 0.0;
  bool prepared_ = false;  // data_ holds the state the next tick solves at (prepare())

  Eigen::VectorXd q_;       // integrated configuration
  Eigen::VectorXd v_;       // integrated velocity
  Eigen::VectorXd q_next_;  // scratch for the integration step
  Eigen::VectorXd dq_;      // scratch: v dt
  Eigen::VectorXd qdd_;
  Command command_;
  Eigen::VectorXd tau_feedforward_;  // the last optimal QP torques
  int qp_failures_ = 0;
  qp::Status last_status_ = qp::Status::kOptimal;
};

}  // namespace servowalk::wbc
