// The floating-base estimator on ideal sensors of a walk in closed loop on the controller's own
// model, whose state is the truth: joints and IMU alone, with the feet the plan puts on the
// floor, give back the base's pose and velocity.
#include "servowalk/control/floating_base_estimator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "closed_loop.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"

namespace servowalk::control {
namespace {

using testing::ClosedLoop;
using testing::hrp4like;

TEST(FloatingBaseEstimator, GivesBackTheBaseOfAWalkFromJointsImuAndContacts) {
  VisualWalkingSettings settings;
  settings.whole_body.posture = {1.0, 0.1};
  settings.walking.emplace().zmp_margin_x = 0.04;
  ClosedLoop loop(hrp4like(), settings);
  VisualWalkingController& controller = loop.controller();
  controller.walking()->setVelocity(Eigen::Vector3d(0.2, 0.05, 0.2));
  FloatingBaseEstimator estimator(hrp4like(), {});
  estimator.reset(loop.state(), 0.0);
  double position_error = 0.0;
  double velocity_error = 0.0;
  double orientation_error = 0.0;
  // The truth's departure from the estimator's premise: per stance, the most a sole in
  // contact moved from where it touched down (the model's soles creep under the contacts'
  // velocity damping); summed over the stances, it bounds the position error.
  model::Data data(hrp4like().model);
  const std::array<int, 2> soles{hrp4like().left_foot.frame, hrp4like().right_foot.frame};
  std::array<Eigen::Vector3d, 2> touchdown;
  std::array<double, 2> stance_creep{0.0, 0.0};
  std::array<bool, 2> down{true, true};
  double creep = 0.0;
  double stance_speed = 0.0;  // the fastest a sole on the floor moved: it bounds the velocity's
                              // error as the creep bounds the position's
  model::forwardKinematics(hrp4like().model, data, loop.state().q, loop.state().v);
  for (int side = 0; side < 2; ++side) {
    touchdown[side] = model::framePlacement(hrp4like().model, data, soles[side]).p;
  }
  loop.runUntil(6.0, [&](double t) {
    const wbc::RobotState& truth = loop.state();
    const WalkingBridge& walk = *controller.walking();
    const std::array<bool, 2> contact{walk.plannedContact(0), walk.plannedContact(1)};
    const std::array<double, 2> forces{controller.wholeBody().qp().contactWrench(0)[2],
                                       controller.wholeBody().qp().contactWrench(1)[2]};
    const wbc::RobotState& estimate =
        estimator.update(testing::idealReadings(hrp4like(), truth, t), contact, forces);
    model::forwardKinematics(hrp4like().model, data, truth.q, truth.v);
    for (int side = 0; side < 2; ++side) {
      const Eigen::Vector3d p = model::framePlacement(hrp4like().model, data, soles[side]).p;
      if (contact[side] && !down[side]) {
        touchdown[side] = p;
        creep += stance_creep[side];
        stance_creep[side] = std::abs(p.z() - touchdown[1 - side].z());  // the floor projection
      }
      if (contact[side]) {
        stance_creep[side] = std::max(stance_creep[side], (p - touchdown[side]).norm());
        stance_speed =
            std::max(stance_speed, model::frameVelocity(hrp4like().model, data, soles[side],
                                                        model::Reference::kLocalWorldAligned)
                                       .head<3>()
                                       .norm());
      }
      down[side] = contact[side];
    }
    position_error = std::max(position_error, (estimate.q.head<3>() - truth.q.head<3>()).norm());
    velocity_error = std::max(velocity_error, (estimate.v.head<6>() - truth.v.head<6>()).norm());
    orientation_error = std::max(orientation_error,
                                 Eigen::Quaterniond(estimate.q.segment<4>(3))
                                     .angularDistance(Eigen::Quaterniond(truth.q.segment<4>(3))));
    ASSERT_EQ(estimate.q.tail(hrp4like().model.njoints()),
              truth.q.tail(hrp4like().model.njoints()));
  });
  ASSERT_TRUE(loop.healthy());
  EXPECT_GE(controller.walking()->generator().steps(), 6);
  EXPECT_LT(orientation_error, 1e-9);
  creep += stance_creep[0] + stance_creep[1];
  EXPECT_GT(creep, 0.0);  // the bounds below are not vacuous
  EXPECT_LE(position_error, creep + 1e-9) << "creep " << creep;
  EXPECT_LE(velocity_error, stance_speed + 1e-9) << "stance speed " << stance_speed;
}

// A real IMU's filter has its own world, turned about the vertical from the controller's: the
// estimator turns it onto the controller's at its first update, from the state it was reset at.
TEST(FloatingBaseEstimator, TurnsTheImusWorldOntoTheControllers) {
  VisualWalkingSettings settings;
  settings.whole_body.posture = {1.0, 0.1};
  settings.walking.emplace().zmp_margin_x = 0.04;
  ClosedLoop loop(hrp4like(), settings);
  loop.controller().walking()->setVelocity(Eigen::Vector3d(0.1, 0.0, 0.2));
  FloatingBaseEstimator estimator(hrp4like(), {});
  estimator.reset(loop.state(), 0.0);
  const Eigen::Quaterniond imu_world_from_world(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  double orientation_error = 0.0;
  double position_error = 0.0;
  loop.runUntil(3.0, [&](double t) {
    const WalkingBridge& walk = *loop.controller().walking();
    wbc::SensorReadings readings = testing::idealReadings(hrp4like(), loop.state(), t);
    readings.imu.orientation = imu_world_from_world * readings.imu.orientation;
    const wbc::RobotState& estimate =
        estimator.update(readings, {walk.plannedContact(0), walk.plannedContact(1)},
                         {loop.controller().wholeBody().qp().contactWrench(0)[2],
                          loop.controller().wholeBody().qp().contactWrench(1)[2]});
    orientation_error = std::max(
        orientation_error, Eigen::Quaterniond(estimate.q.segment<4>(3))
                               .angularDistance(Eigen::Quaterniond(loop.state().q.segment<4>(3))));
    position_error =
        std::max(position_error, (estimate.q.head<3>() - loop.state().q.head<3>()).norm());
  });
  ASSERT_TRUE(loop.healthy());
  EXPECT_LT(orientation_error, 1e-9);
  EXPECT_LT(position_error, 1e-3);  // the soles' creep, as above
}

}  // namespace
}  // namespace servowalk::control
