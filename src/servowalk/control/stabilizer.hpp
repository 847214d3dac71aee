#pragma once

#include <Eigen/Core>
#include <array>

#include "servowalk/control/foot_force_sensors.hpp"
#include "servowalk/control/wrench_distribution.hpp"
#include "servowalk/model/data.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/walking/pattern_generator.hpp"

namespace servowalk::control {

// Gains of the stabiliser (docs/stabilizer.md says how to tune them).
struct StabilizerSettings {
  // DCM feedback: z_d = z_ref + k_ξ (ξ − ξ_ref) + k_i ∫(ξ − ξ_ref), the integral leaking
  // over dcm_integral_time_constant; k_ξ > 1 makes the DCM error converge.
  double dcm_gain = 2.0;
  double dcm_integral_gain = 0.0;            // 1/s
  double dcm_integral_time_constant = 10.0;  // s
  WrenchDistributionSettings distribution;
  // Ankle CoP admittance: each sole's roll and pitch reference turns at −A (τ_d − τ_m), the
  // error of the floor's torque about the sole (rad/(N m s)).
  double cop_admittance = 0.01;
  // rad/s, the fastest a stance sole turns under the CoP admittance: a sole that lands on an
  // edge flattens this slowly, its far edge meeting the floor without a slap.
  double max_rotation_rate = 0.02;
  // Foot force difference control: the feet's heights move apart at −K (Δf_d − Δf_m), Δf the
  // left minus the right normal force (m/(N s)), in double support.
  double force_difference_admittance = 1e-5;
  // s: in single support the height difference returns to zero over this.
  double leak_time_constant = 0.2;
  // A swinging sole's height, roll and pitch follow the plan's on the measured robot: their
  // offsets are K_p e + ∫ K_i e of the error e = plan − measured, which the servos' and the
  // stance's compliance would otherwise leave as a sole landing early, late or on an edge.
  double swing_proportional = 0.5;  // dimensionless
  double swing_feedback = 100.0;    // K_i, 1/s
  // K_r, 1/s²: the offsets' rates also integrate the error (K_r ∫∫ e), so that the offsets
  // follow the servos' and the stance's compliance as it changes through the swing (the stance
  // ankle's as the ZMP moves along the sole) without lagging it by its rate / K_i. The loop's
  // poles are those of (1 + K_p) s² + K_i s + K_r: K_r = K_i² / (4 (1 + K_p)) is critically
  // damped (1667 at these K_p and K_i; 2500 is a little under).
  double swing_rate_feedback = 2500.0;
  // m/s: a sole the plan has put down but that does not touch the floor yet descends at this
  // (its target, in swing): the floor found at touchdown is off by tens of micrometres, and
  // the contact waits for the touchdown a few ticks (WalkingSettings::max_touchdown_delay).
  double landing_speed = 0.002;
  // Of m g: the sensed normal force at which a swinging sole has touched down. It then stops
  // where it touched until the plan puts it down, and its height there is the floor's that the
  // next swings land on (the estimate's floor, which the stance sole's sinking into the floor
  // moves against the planned one).
  double touchdown_weight_share = 0.02;
  // m: a touchdown is looked for once the plan's sole descends this low above the floor (earlier
  // in the swing the foot's own accelerations and a lift-off's rebound read as forces that size).
  double touchdown_height = 0.005;
  double max_foot_rotation = 0.15;      // rad
  double max_height_difference = 0.02;  // m
};

// The walking stabiliser of a position-controlled humanoid (Caron, Kheddar, Tempier, ICRA 2019;
// after Kajita et al. 2010), closing the loop that the whole-body QP, on its integrated state,
// leaves open. Each tick:
//   1. DCM feedback: the measured DCM ξ = c + ċ/ω against the plan's gives the desired ZMP;
//   2. the net wrench that puts the ZMP there, f = m (c̈_d − g) with c̈_d = ω² (c − z_d) (the
//      LIPM), is distributed between the feet on the floor (WrenchDistribution);
//   3. admittance realises the feet's wrenches with position-controlled joints: each sole's
//      roll and pitch turn toward its desired CoP, and in double support the two soles'
//      heights move apart toward the desired force difference.
// The soles' displacements, relative to the base, become offsets of the leg joints (damped
// least squares on the soles' Jacobians), added to the joint targets the QP integrated.
// Allocation-free once built.
class Stabilizer {
 public:
  Stabilizer(const model::RobotModule& robot, const StabilizerSettings& settings, double dt);

  void reset();
  // What the stabiliser reads at one tick.
  struct Input {
    const walking::WalkingReferences* plan;      // the pattern generator's references
    double omega;                                // 1/s, of its LIPM
    double floor_z;                              // m
    std::array<model::SE3, 2> X_world_sole_ref;  // the soles' references (the foot tasks')
    std::array<bool, 2> planned_contact;         // the controller's contacts
    std::array<bool, 2> sensed_contact;          // the feet the sensors find on the floor
    double left_share;               // of the normal force the whole-body QP gives the left foot
    const model::Data* measured;     // kinematics and CoM of the measured (estimated) state
    const FootForceSensors* forces;  // the feet's sensed wrenches
    const model::Data* solved;       // kinematics of the state whose joint targets get the offsets
  };
  void update(const Input& input);

  // The offsets of the joint targets (rad, njoints).
  [[nodiscard]] const Eigen::VectorXd& jointOffsets() const { return joint_offsets_; }
  // The last tick's desired ZMP and DCM error (m, world x-y) and the desired wrenches.
  [[nodiscard]] const Eigen::Vector2d& desiredZmp() const { return zmp_desired_; }
  [[nodiscard]] const Eigen::Vector2d& dcmError() const { return dcm_error_; }
  [[nodiscard]] const WrenchDistribution& distribution() const { return distribution_; }
  // Ticks whose wrench distribution failed (the previous one was kept).
  [[nodiscard]] int distributionFailures() const { return distribution_failures_; }
  // The soles' offsets relative to the base: rotations (rad, about their x and y), heights
  // (m) and, in double support, the height difference (m, left minus right).
  [[nodiscard]] const Eigen::Vector2d& footRotation(int side) const { return rotations_[side]; }
  [[nodiscard]] double footHeight(int side) const { return heights_[side]; }
  [[nodiscard]] double heightDifference() const { return height_difference_; }
  // The floor's height the swinging soles land on, on the measured robot, above the planned
  // floor (m): the measured sole's at the last touchdown.
  [[nodiscard]] double floorOffset() const { return floor_offset_; }
  // Whether each sole touched the floor at the last update (its sensed normal force above
  // touchdown_weight_share of the weight).
  [[nodiscard]] const std::array<bool, 2>& touching() const { return touching_; }

 private:
  void admittance(const Input& input, const std::array<model::SE3, 2>& X_world_sole);
  // The swinging sole's offsets toward the height and orientation it should have (the plan's
  // above the floor found at touchdown, or where it touched down).
  void swing(int side, const Input& input, const model::SE3& X_world_sole);
  // Whether the floor's normal force on the sole is that of a touchdown.
  bool touching(int side, const Input& input);
  // Whether the sole is swinging or touched down early, the plan not putting it down yet; finds
  // its touchdown.
  bool airborne(int side, const Input& input, const model::SE3& X_world_sole);
  void jointsFromSoles(const model::Data& solved, const std::array<model::SE3, 2>& X_world_sole);

  const model::RobotModule& robot_;
  StabilizerSettings settings_;
  double dt_;
  double mass_;
  WrenchDistribution distribution_;
  std::array<int, 2> soles_;
  Eigen::Vector2d dcm_integral_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d dcm_error_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d zmp_desired_ = Eigen::Vector2d::Zero();
  std::array<Eigen::Vector2d, 2> rotations_{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  std::array<double, 2> heights_{0.0, 0.0};
  // The swing feedback's proportional part (rotation about x, y; height) of each sole.
  std::array<Eigen::Vector3d, 2> swing_proportional_{Eigen::Vector3d::Zero(),
                                                     Eigen::Vector3d::Zero()};
  // The swing feedback's rates of each sole's offsets (roll and pitch rad/s, height m/s).
  std::array<Eigen::Vector3d, 2> swing_rates_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  // How far each landing sole's target has descended below the plan's, landing late (m).
  std::array<double, 2> descents_{0.0, 0.0};
  double height_difference_ = 0.0;
  double touchdown_force_;  // N
  // Whether each sole has left the floor since its last stance, and where it touched down
  // (m, measured, world z) once it has.
  std::array<bool, 2> swinging_{false, false};
  std::array<bool, 2> touched_{false, false};
  std::array<bool, 2> touching_{true, true};
  std::array<double, 2> touch_height_{0.0, 0.0};
  double floor_offset_ = 0.0;
  int distribution_failures_ = 0;
  Eigen::MatrixXd J_;  // 6 x nv scratch
  Eigen::VectorXd joint_offsets_;
};

}  // namespace servowalk::control
