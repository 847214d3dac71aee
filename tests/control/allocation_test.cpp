// The control layer's tick allocates nothing once warmed up: the mission's controller (the
// tracker, the coupling, the pattern generator and its MPC, the whole-body QP) in closed loop
// on its own state with a synthetic camera, counted from before the first step to the hand's
// reach.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "closed_loop.hpp"

namespace servowalk::control {
namespace {

TEST(VisualWalkingController, TheTickAllocatesNothing) {
  testing::ClosedLoop loop(testing::hrp4like(), testing::missionSettings());
  const model::SE3 target = testing::targetFacingTheOrigin({1.8, -0.8, 0.95});
  const auto never = [](double) { return false; };
  loop.runUntil(0.4, target, never);
  std::size_t allocations = 0;
  {
    const servowalk::testing::AllocationCounter counter;
    loop.runUntil(20.0, target, never);
    allocations = counter.count();
  }
  ASSERT_TRUE(loop.healthy());
  EXPECT_GE(loop.controller().walking()->generator().steps(), 8);  // it walked meanwhile
  EXPECT_TRUE(loop.controller().visualServo()->handEnabled());     // and reached
  EXPECT_EQ(allocations, 0U);
}

}  // namespace
}  // namespace servowalk::control
