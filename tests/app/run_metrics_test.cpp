#include "servowalk/app/run_metrics.hpp"

#include <gtest/gtest.h>

#include "servowalk/model/urdf_loader.hpp"

namespace servowalk::app {
namespace {

class RunMetricsTest : public ::testing::Test {
 protected:
  RunMetricsTest()
      : model_(model::loadUrdf(std::string(SERVOWALK_SOURCE_DIR) + "/robots/biped12/biped12.urdf")),
        q_(Eigen::VectorXd::Zero(model_.nq)) {
    criteria_.settle_time = 0.5;
  }

  model::Model model_;
  Criteria criteria_;
  Eigen::VectorXd q_;
};

TEST_F(RunMetricsTest, ComDriftCountsFromWhereTheRobotStoodAfterSettling) {
  RunMetrics metrics(model_, criteria_, 10);
  metrics.addTick(0.0, q_, Eigen::Vector3d(0.0, 0.0, 0.7), 0.1, 1.0);  // before settling
  metrics.addTick(0.5, q_, Eigen::Vector3d(0.01, 0.0, 0.7), 0.1, 1.0);
  metrics.addTick(1.0, q_, Eigen::Vector3d(0.013, 0.004, 0.7), 0.1, 1.0);
  metrics.addTick(1.5, q_, Eigen::Vector3d(0.01, 0.001, 0.7), 0.1, 1.0);
  EXPECT_NEAR(metrics.comDrift(), 0.005, 1e-12);
}

TEST_F(RunMetricsTest, ZmpMarginIsTheSmallestDefinedOne) {
  RunMetrics metrics(model_, criteria_, 10);
  EXPECT_FALSE(metrics.minZmpMargin().has_value());
  metrics.addTick(0.0, q_, Eigen::Vector3d::Zero(), 0.03, 1.0);
  metrics.addTick(0.1, q_, Eigen::Vector3d::Zero(), std::nullopt, 1.0);
  metrics.addTick(0.2, q_, Eigen::Vector3d::Zero(), -0.01, 1.0);
  EXPECT_DOUBLE_EQ(*metrics.minZmpMargin(), -0.01);
}

TEST_F(RunMetricsTest, TorqueRatioAndLimitViolationAreTheWorstOverTheRun) {
  RunMetrics metrics(model_, criteria_, 10);
  metrics.addTorqueRatio(0.5);
  metrics.addTorqueRatio(1.5);
  metrics.addTorqueRatio(0.2);
  EXPECT_DOUBLE_EQ(metrics.maxTorqueRatio(), 1.5);
  Eigen::VectorXd q = q_;
  q[7 + 2] = model_.q_upper[2] + 0.02;
  metrics.addTick(0.0, q, Eigen::Vector3d::Zero(), 0.1, 1.0);
  metrics.addTick(0.1, q_, Eigen::Vector3d::Zero(), 0.1, 1.0);
  EXPECT_NEAR(metrics.maxJointLimitViolation(), 0.02, 1e-12);
}

TEST_F(RunMetricsTest, TickTimesArePercentilesOfTheRecordedTicks) {
  RunMetrics metrics(model_, criteria_, 100);
  for (int k = 1; k <= 100; ++k) {
    metrics.addTick(0.0, q_, Eigen::Vector3d::Zero(), 0.1, k);
  }
  const TickTimes times = metrics.tickTimes();
  EXPECT_DOUBLE_EQ(times.median, 50.0);
  EXPECT_DOUBLE_EQ(times.p99, 99.0);
  EXPECT_DOUBLE_EQ(times.max, 100.0);
}

}  // namespace
}  // namespace servowalk::app
