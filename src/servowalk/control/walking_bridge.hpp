#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>

#include "servowalk/model/data.hpp"
#include "servowalk/model/se3.hpp"
#include "servowalk/walking/pattern_generator.hpp"
#include "servowalk/wbc/controller.hpp"

namespace servowalk::control {

// Where the CoM fed back to the pattern generator at each MPC sample comes from.
enum class ComFeedback {
  kModel,     // the state the QP solves at (what the CoM task tracks)
  kMeasured,  // the measured state
  kNone,      // open loop: the plan's own CoM
};

// Settings of the walk: the Herdt et al. 2010 MPC, the pattern generator around it and the
// bridge's feedback (docs/scenario.md, tasks.walk, names each key).
struct WalkingSettings {
  double step_height = 0.05;  // m, swing apex
  // m and m/s: the swing's last landing_height entered at landing_speed, decelerating to rest
  // (0: none).
  double landing_height = walking::PatternSettings{}.landing_height;
  double landing_speed = walking::PatternSettings{}.landing_speed;
  int stop_steps = walking::PatternSettings{}.stop_steps;
  double max_relative_yaw = walking::PatternSettings{}.max_relative_yaw;  // rad between feet
  double ending_time = walking::PatternSettings{}.ending_time;            // s, CoM centring
  double freeze_time = walking::WalkingMpcSettings{}.freeze_time;         // s before touchdown
  double step_time = 0.8;      // s: single support, then one mpc_period of double support
  double mpc_period = 0.1;     // s, T
  int horizon = 16;            // N samples
  double zmp_margin_x = 0.02;  // m, the MPC's security margins inside the sole (length, width)
  double zmp_margin_y = 0.02;
  // The MPC's cost weights: α velocity tracking (over velocity_window samples), β ZMP centring
  // on the footsteps, γ jerk, δ sideways footsteps (walking::WalkingMpcSettings).
  double velocity_weight = 1.0;
  int velocity_window = 1;
  double zmp_weight = 1e-6;
  double jerk_weight = 1e-5;
  double lateral_step_weight = walking::WalkingMpcSettings{}.lateral_step_weight;
  std::optional<double> com_height;     // m above the soles; default: the initial CoM's
  std::optional<double> feet_distance;  // m, nearest lateral sole-centre distance; default:
                                        // the initial stance's
  // The reachable region of the next sole centre (walking::WalkingMpcSettings::reachable),
  // shifted along y so that its first vertex lies at feet_distance; default: the MPC's.
  std::optional<std::array<Eigen::Vector2d, 5>> reachable;
  ComFeedback com_feedback = ComFeedback::kModel;
  // Re-anchoring: while the measured DCM is more than reanchor_dcm_error (m, x-y) from the
  // solved state's (and until it is back within half of it), the whole-body controller removes
  // reanchor_share of the measured − integrated floating base at each tick, so that the plan,
  // fed back from the model, sees a disturbance (0 m: off).
  double reanchor_dcm_error = 0.025;
  double reanchor_share = 0.1;
  // s: with the feet's touchdowns sensed (WalkingBridge::setTouchdowns), the longest a planned
  // contact waits for its foot to touch the floor.
  double max_touchdown_delay = 0.03;
};

// The walk's bridge to the whole-body controller: a walking::WalkingPatternGenerator fed with a
// velocity reference, whose references drive, before each of the controller's ticks, the CoM
// task, both foot tasks (sole poses with velocity and acceleration fed forward), the contact
// switches (through the controller's ramps) and the torso's and pelvis's yaw. Allocates only in
// start().
class WalkingBridge {
 public:
  WalkingBridge(const WalkingSettings& settings, double control_period);

  // Captures the initial stance and CoM of a controller just reset and builds the generator:
  // the MPC's CoM height is the CoM's height above the soles unless set, the nearest lateral
  // footstep distance the initial stance's unless set, and its sole the controller's contact
  // surfaces (the smaller of the two where they differ).
  // `t` (s): the time of the controller's reset; the generator advances from the next tick.
  void start(wbc::WholeBodyController& controller, double t);

  // The velocity reference from now on: walking frame, (vx, vy) m/s and yaw rate rad/s.
  void setVelocity(const Eigen::Vector3d& velocity) { velocity_ = velocity; }
  [[nodiscard]] const Eigen::Vector3d& velocity() const { return velocity_; }
  // Whether each foot's sensors find it on the floor. From the first call on, a planned contact
  // starts (the controller's ramp) once its foot touches, or max_touchdown_delay after the plan
  // put it down, and the other foot's release waits for it: a sole still above the floor is not
  // loaded.
  void setTouchdowns(const std::array<bool, 2>& touching) { touching_ = touching; }

  // Sets the controller's references for time t (s). `measured` and `solved`: kinematics and
  // CoM of the measured state and of the state this tick's QP solves at (the integrated state
  // in position mode, the measured one in torque mode). Returns false when the MPC failed on
  // this tick (the generator then keeps its last plan).
  bool apply(wbc::WholeBodyController& controller, double t, const model::Data& measured,
             const model::Data& solved);

  [[nodiscard]] const walking::WalkingPatternGenerator& generator() const { return *generator_; }
  // The pattern generator's settings as started (CoM height, soles, reachable region).
  [[nodiscard]] const walking::PatternSettings& patternSettings() const { return pattern_; }
  // True while the generator plans foot `side` (0 left, 1 right) on the ground.
  [[nodiscard]] bool plannedContact(int side) const;
  [[nodiscard]] int mpcFailures() const { return mpc_failures_; }
  // ω = √(g/h) of the MPC's LIPM (1/s) and the floor's height under the initial soles (m).
  [[nodiscard]] double omega() const { return omega_; }
  [[nodiscard]] double floorHeight() const { return floor_z_; }
  // |ξ_measured − ξ_solved| (m, x-y) at the last tick, and how many times re-anchoring began.
  [[nodiscard]] double dcmDivergence() const { return dcm_divergence_; }
  [[nodiscard]] int reanchorings() const { return reanchorings_; }

 private:
  void applyFoot(wbc::WholeBodyController& controller, int side);
  // The contact switches the plan asks for at time t, a landing waiting for its touchdown.
  void switchContacts(wbc::WholeBodyController& controller, double t);
  void reanchor(wbc::WholeBodyController& controller, const model::Data& measured,
                const model::Data& solved);
  // The DCM ξ = c + ċ/ω of a state's CoM (x-y, m), ω of the MPC's LIPM.
  [[nodiscard]] Eigen::Vector2d dcm(const model::Data& data) const;

  WalkingSettings settings_;
  double dt_;
  walking::PatternSettings pattern_;
  std::optional<walking::WalkingPatternGenerator> generator_;
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  std::array<model::SE3, 2> X_world_foot0_;     // initial sole poses
  std::array<Eigen::Matrix3d, 2> R_yaw0_foot_;  // initial sole orientations, yaw removed
  Eigen::Matrix3d R_yaw0_torso_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_world_torso0_ = Eigen::Vector3d::Zero();  // unweighted: orientation only
  Eigen::Matrix3d R_yaw0_pelvis_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_world_pelvis0_ = Eigen::Vector3d::Zero();  // unweighted: orientation only
  std::array<bool, 2> in_contact_{true, true};
  std::array<bool, 2> releasing_{false, false};
  std::array<bool, 2> touching_{true, true};
  // Contacts the plan has added or released that wait for a touchdown, and since when (s).
  std::array<bool, 2> landing_{false, false};
  std::array<bool, 2> release_waiting_{false, false};
  std::array<double, 2> landing_since_{0.0, 0.0};
  int mpc_failures_ = 0;
  double start_time_ = 0.0;       // s
  double omega_ = 1.0;            // 1/s, √(g/h) of the MPC's LIPM
  double floor_z_ = 0.0;          // m
  double base_correction_ = 0.0;  // the controller's own base_correction, restored after
  double dcm_divergence_ = 0.0;
  bool reanchoring_ = false;
  int reanchorings_ = 0;
};

}  // namespace servowalk::control
