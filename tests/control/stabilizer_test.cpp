// The stabiliser's feedback laws, one at a time, on hrp4like standing in half-sitting: the DCM
// feedback's desired ZMP, and the directions the admittance moves the soles relative to the
// base (checked on the kinematics of the joint offsets it gives).
#include "servowalk/control/stabilizer.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <utility>

#include "closed_loop.hpp"
#include "servowalk/model/center_of_mass.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/model/standing_pose.hpp"

namespace servowalk::control {
namespace {

using testing::hrp4like;

constexpr double kDt = 0.005;

// Readings whose feet's sensors give the floor wrenches `ground` (at the soles, world axes) on
// hrp4like standing in `q`.
wbc::SensorReadings readingsFor(const Eigen::VectorXd& q,
                                const std::array<model::Vector6d, 2>& ground) {
  const model::RobotModule& robot = hrp4like();
  const model::Model& model = robot.model;
  model::Data data(model);
  model::forwardKinematics(model, data, q, Eigen::VectorXd::Zero(model.nv));
  wbc::SensorReadings readings =
      testing::idealReadings(robot, {q, Eigen::VectorXd::Zero(model.nv)}, 0.0);
  for (int side = 0; side < 2; ++side) {
    readings.foot_wrenches[side] = forceTorqueReading(robot, data, side, ground[side]);
  }
  return readings;
}

struct Standing {
  Standing()
      : q(model::halfSittingOnFloor(hrp4like())), data(hrp4like().model), forces(hrp4like()) {
    model::forwardKinematics(hrp4like().model, data, q, Eigen::VectorXd::Zero(hrp4like().model.nv));
    model::centerOfMass(hrp4like().model, data);
    plan.com_position = data.p_world_com;
    for (int side = 0; side < 2; ++side) {
      X_sole[side] = model::framePlacement(hrp4like().model, data, frames[side]);
    }
    X_ref = X_sole;
  }
  // One update with the floor pushing `ground` on the feet, both planned and sensed down.
  void update(Stabilizer& stabilizer, const std::array<model::Vector6d, 2>& ground) {
    update(stabilizer, ground, {true, true}, 0.0);
  }
  // One update with the feet the controller has on the floor (`planned`, sensed as well) and
  // the floor at floor_z (m).
  void update(Stabilizer& stabilizer, const std::array<model::Vector6d, 2>& ground,
              const std::array<bool, 2>& planned, double floor_z) {
    model::Data relative(hrp4like().model);
    Eigen::VectorXd q_relative = q;
    q_relative.head<7>() << 0, 0, 0, 0, 0, 0, 1;
    model::forwardKinematics(hrp4like().model, relative, q_relative,
                             Eigen::VectorXd::Zero(hrp4like().model.nv));
    const Eigen::Matrix3d R = Eigen::Quaterniond(q.segment<4>(3)).toRotationMatrix();
    forces.update(readingsFor(q, ground), relative, R);
    Stabilizer::Input input;
    input.plan = &plan;
    input.omega = std::sqrt(9.81 / (data.p_world_com.z()));
    input.floor_z = floor_z;
    input.X_world_sole_ref = X_ref;
    input.planned_contact = planned;
    input.sensed_contact = planned;
    input.left_share = 0.5;
    input.measured = &data;
    input.forces = &forces;
    input.solved = &data;
    stabilizer.update(input);
  }
  // The soles' poses relative to the base after the stabiliser's joint offsets.
  std::array<model::SE3, 2> solesAfter(const Stabilizer& stabilizer) const {
    Eigen::VectorXd q_offset = q;
    q_offset.tail(hrp4like().model.njoints()) += stabilizer.jointOffsets();
    model::Data after(hrp4like().model);
    model::forwardKinematics(hrp4like().model, after, q_offset,
                             Eigen::VectorXd::Zero(hrp4like().model.nv));
    return {model::framePlacement(hrp4like().model, after, frames[0]),
            model::framePlacement(hrp4like().model, after, frames[1])};
  }
  // The floor's wrench on a foot of normal force f_z with its CoP at `cop` in the sole frame.
  model::Vector6d wrenchAt(int side, double f_z, const Eigen::Vector2d& cop) const {
    const Eigen::Vector3d p_world = X_sole[side].actPoint({cop.x(), cop.y(), 0.0});
    const Eigen::Vector3d f(0.0, 0.0, f_z);
    model::Vector6d w;
    w << f, (p_world - X_sole[side].p).cross(f);
    return w;
  }

  Eigen::VectorXd q;
  model::Data data;
  FootForceSensors forces;
  walking::WalkingReferences plan;
  std::array<int, 2> frames{hrp4like().left_foot.frame, hrp4like().right_foot.frame};
  std::array<model::SE3, 2> X_sole;
  std::array<model::SE3, 2> X_ref;  // the soles' references
};

// The right foot swinging, its plan at height z (m, above the floor) moving at v_z (m/s).
void swingRight(Standing& standing, double z, double v_z) {
  walking::FootReference& foot = standing.plan.feet[1];
  foot.in_contact = false;
  foot.position.z() = z;
  foot.velocity.z() = v_z;
  standing.X_ref[1].p.z() = standing.X_sole[1].p.z() + z;
}

// forceTorqueReading inverts FootForceSensors::update: the readings it makes from floor wrenches,
// on a base turned and tilted, give those wrenches back.
TEST(FootForceSensors, ReadBackTheFloorWrenchesTheirReadingsWereMadeFrom) {
  const model::RobotModule& robot = hrp4like();
  const model::Model& model = robot.model;
  Eigen::VectorXd q = model::halfSittingOnFloor(robot);
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()));
  q.segment<4>(3) = turn.coeffs();
  model::Data world(model);
  model::forwardKinematics(model, world, q, Eigen::VectorXd::Zero(model.nv));
  Eigen::VectorXd q_relative = q;
  q_relative.head<3>().setZero();
  q_relative.segment<4>(3) = Eigen::Quaterniond::Identity().coeffs();
  model::Data relative(model);
  model::forwardKinematics(model, relative, q_relative, Eigen::VectorXd::Zero(model.nv));
  const std::array<model::Vector6d, 2> floor{
      (model::Vector6d() << 3.0, -2.0, 150.0, 1.5, -4.0, 0.2).finished(),
      (model::Vector6d() << -1.0, 4.0, 230.0, -2.5, 3.0, -0.1).finished()};
  wbc::SensorReadings readings;
  for (int side = 0; side < 2; ++side) {
    readings.foot_wrenches[side] = forceTorqueReading(robot, world, side, floor[side]);
  }
  FootForceSensors sensors(robot);
  sensors.update(readings, relative, turn.toRotationMatrix());
  for (int side = 0; side < 2; ++side) {
    EXPECT_LT((sensors.groundWrench(side) - floor[side]).cwiseAbs().maxCoeff(), 1e-9) << side;
  }
}

TEST(Stabilizer, TheDesiredZmpLeadsTheDcmErrorByTheGain) {
  Standing standing;
  StabilizerSettings settings;
  Stabilizer stabilizer(hrp4like(), settings, kDt);
  standing.data.v_world_com = Eigen::Vector3d(0.1, -0.05, 0.0);  // measured, the plan still
  const double weight = hrp4like().model.totalMass() * 9.81;
  standing.update(stabilizer, {standing.wrenchAt(0, weight / 2, {0.0, 0.0}),
                               standing.wrenchAt(1, weight / 2, {0.0, 0.0})});
  const double omega = std::sqrt(9.81 / standing.data.p_world_com.z());
  const Eigen::Vector2d expected = standing.data.p_world_com.head<2>() +
                                   settings.dcm_gain * standing.data.v_world_com.head<2>() / omega;
  EXPECT_LT((stabilizer.desiredZmp() - expected).norm(), 1e-12);
}

// The measured CoPs behind the desired ones: both soles pitch toes down relative to the base.
// The left foot carrying less than the right while they should share: the left sole moves
// down relative to the base, the right one up.
TEST(Stabilizer, TheAdmittanceMovesTheSolesTowardTheirDesiredWrenches) {
  Standing standing;
  Stabilizer stabilizer(hrp4like(), {}, kDt);
  const double weight = hrp4like().model.totalMass() * 9.81;
  for (int k = 0; k < 20; ++k) {
    standing.update(stabilizer, {standing.wrenchAt(0, 0.4 * weight, {-0.05, 0.0}),
                                 standing.wrenchAt(1, 0.6 * weight, {-0.05, 0.0})});
  }
  const std::array<model::SE3, 2> after = standing.solesAfter(stabilizer);
  for (int side = 0; side < 2; ++side) {
    const Eigen::AngleAxisd turn(standing.X_sole[side].R.transpose() * after[side].R);
    const Eigen::Vector3d rotation = turn.angle() * turn.axis();  // sole axes
    EXPECT_GT(rotation.y(), 1e-4) << "side " << side;             // about +y: toes down
    EXPECT_NEAR(rotation.y(), stabilizer.footRotation(side).y(), 1e-6);
  }
  EXPECT_LT(after[0].p.z() - standing.X_sole[0].p.z(), -1e-6);
  EXPECT_GT(after[1].p.z() - standing.X_sole[1].p.z(), 1e-6);
}

// A swinging sole that feels the floor while its plan descends near it has touched down: the
// floor the swings land on is where the measured sole touched, above the planned floor by what
// the measured robot stands higher than the real one (floor_z below the measured soles).
TEST(Stabilizer, ATouchdownGivesTheFloorTheSwingsLandOn) {
  Standing standing;
  Stabilizer stabilizer(hrp4like(), {}, kDt);
  const double weight = hrp4like().model.totalMass() * 9.81;
  constexpr double kFloorZ = -3e-4;  // m
  swingRight(standing, 0.001, -0.005);
  const model::Vector6d stance = standing.wrenchAt(0, weight, {0.0, 0.0});
  standing.update(stabilizer, {stance, model::Vector6d::Zero()}, {true, false}, kFloorZ);
  EXPECT_FALSE(stabilizer.touching()[1]);
  EXPECT_EQ(stabilizer.floorOffset(), 0.0);
  standing.update(stabilizer, {stance, standing.wrenchAt(1, 0.03 * weight, {0.0, 0.0})},
                  {true, false}, kFloorZ);
  EXPECT_TRUE(stabilizer.touching()[1]);
  EXPECT_NEAR(stabilizer.floorOffset(), standing.X_sole[1].p.z() - kFloorZ, 1e-12);
}

// Early in the swing (the plan's sole rising, or high above the floor) a force on the sole is
// the foot's own dynamics or a lift-off's rebound, not a touchdown.
TEST(Stabilizer, AForceOnTheSoleEarlyInTheSwingIsNoTouchdown) {
  const double weight = hrp4like().model.totalMass() * 9.81;
  for (const auto& [z, v_z] : {std::pair{0.002, 0.05}, std::pair{0.02, -0.05}}) {
    Standing standing;
    Stabilizer stabilizer(hrp4like(), {}, kDt);
    swingRight(standing, z, v_z);
    const model::Vector6d stance = standing.wrenchAt(0, weight, {0.0, 0.0});
    standing.update(stabilizer, {stance, model::Vector6d::Zero()}, {true, false}, -3e-4);
    standing.update(stabilizer, {stance, standing.wrenchAt(1, 0.03 * weight, {0.0, 0.0})},
                    {true, false}, -3e-4);
    EXPECT_EQ(stabilizer.floorOffset(), 0.0) << "z = " << z;
  }
}

// The plan's sole still descending a millimetre: a sole that does not feel the floor follows it
// down (its height offset relative to the base goes down), one that touched down stays where
// it touched.
TEST(Stabilizer, ASoleThatTouchedDownStopsWhereItTouched) {
  const double weight = hrp4like().model.totalMass() * 9.81;
  std::array<double, 2> heights{};
  for (const bool touch : {false, true}) {
    Standing standing;
    Stabilizer stabilizer(hrp4like(), {}, kDt);
    swingRight(standing, 0.0, -0.005);
    const model::Vector6d stance = standing.wrenchAt(0, weight, {0.0, 0.0});
    const model::Vector6d landing =
        touch ? standing.wrenchAt(1, 0.03 * weight, {0.0, 0.0}) : model::Vector6d::Zero();
    standing.update(stabilizer, {stance, model::Vector6d::Zero()}, {true, false}, 0.0);
    standing.update(stabilizer, {stance, landing}, {true, false}, 0.0);
    standing.X_ref[1].p.z() = standing.X_sole[1].p.z() - 0.001;
    for (int k = 0; k < 10; ++k) {
      standing.update(stabilizer, {stance, landing}, {true, false}, 0.0);
    }
    heights[touch ? 1 : 0] = stabilizer.footHeight(1);
  }
  EXPECT_LT(heights[0], -1e-4);
  EXPECT_NEAR(heights[1], 0.0, 1e-9);
}

}  // namespace
}  // namespace servowalk::control
