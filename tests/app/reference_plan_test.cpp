// The scenario references are smooth and their fed-forward derivatives are the derivatives of
// their positions (finite differences).
#include "servowalk/app/reference_plan.hpp"

#include <gtest/gtest.h>

#include "servowalk/model/standing_pose.hpp"

namespace servowalk::app {
namespace {

TEST(MinimumJerk, DerivativesMatchFiniteDifferencesAndVanishAtTheEnds) {
  const double T = 1.3;
  const double h = 1e-6;
  for (double t = 0.01; t < T; t += 0.05) {
    const Blend b = minimumJerk(t, T);
    // Central differences of a quintic: error O(h²) times its third derivative (≤ 60/T³).
    EXPECT_NEAR(b.ds, (minimumJerk(t + h, T).s - minimumJerk(t - h, T).s) / (2 * h), 1e-7);
    EXPECT_NEAR(b.dds, (minimumJerk(t + h, T).ds - minimumJerk(t - h, T).ds) / (2 * h), 1e-6);
  }
  const Blend start = minimumJerk(0.0, T);
  const Blend end = minimumJerk(T, T);
  EXPECT_EQ(start.s, 0.0);
  EXPECT_EQ(end.s, 1.0);
  EXPECT_EQ(start.ds + start.dds + end.ds + end.dds, 0.0);
}

// The faded sway's CoM velocity and acceleration references (read back through the CoM task
// at rest: ė = -ċ_ref) against finite differences of its position reference.
TEST(ReferencePlan, SwayFeedForwardIsTheDerivativeOfItsPosition) {
  const model::RobotModule module =
      model::loadRobotModule(std::string(SERVOWALK_SOURCE_DIR) + "/robots/hrp4like/module.yaml");
  wbc::WholeBodyController controller(module, {});
  const wbc::RobotState state{model::halfSittingOnFloor(module),
                              Eigen::VectorXd::Zero(module.model.nv)};
  controller.reset(state, 0.0);
  Tasks tasks;
  tasks.com_sway = ComSway{0.04, 0.5, 1, 0.5, 7.0, 2.0};
  ReferencePlan plan(tasks, module);
  plan.start(controller, 0.0);
  const double h = 1e-5;
  const auto com_at = [&](double t) {
    plan.apply(controller, t);
    return Eigen::Vector3d(plan.comReference());
  };
  for (double t = 0.0; t < 8.0; t += 0.13) {
    const Eigen::Vector3d velocity = (com_at(t + h) - com_at(t - h)) / (2 * h);
    const Eigen::Vector3d acceleration =
        (com_at(t + h) - 2.0 * com_at(t) + com_at(t - h)) / (h * h);
    plan.apply(controller, t);
    controller.com().update(controller.model(), controller.data(), state.q, state.v);
    // Tolerances: O(h²) truncation and the second difference's round-off (1e-16 / h²).
    EXPECT_LT((-controller.com().errorRate() - velocity).norm(), 1e-6) << "t " << t;
    EXPECT_LT((controller.com().referenceAcceleration() - acceleration).norm(), 1e-3) << "t " << t;
  }
}

}  // namespace
}  // namespace servowalk::app
