// The visual servoing tasks on the HRP-4-class robot: ė and the predicted ë = J q̈ + J̇q̇
// against finite differences along moving trajectories q ⊕ t v (with moving targets too).
#include <gtest/gtest.h>

#include <random>

#include "allocation_counter.hpp"
#include "servowalk/model/center_of_mass.hpp"
#include "servowalk/model/configuration.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/vision/image_point_task.hpp"
#include "servowalk/vision/pbvs_task.hpp"
#include "shipped_robots.hpp"

namespace servowalk::vision {
namespace {

// Central differences: truncation ~1e-12, round-off ~1e-10 of these magnitudes.
constexpr double kStep = 1e-6;
constexpr double kTolerance = 1e-6;

using servowalk::testing::hrp4like;

Eigen::VectorXd gaussian(int n, std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::VectorXd out(n);
  for (int i = 0; i < n; ++i) {
    out[i] = g(rng);
  }
  return out;
}

// Evaluates a task at the state reached after time t along q ⊕ t v, with a target moved by
// `move(t)` first.
class Trajectory {
 public:
  Trajectory(const Eigen::VectorXd& q, const Eigen::VectorXd& v)
      : model_(hrp4like().model), data_(model_), q_(q), v_(v), q_t_(model_.nq) {}

  void evaluate(wbc::Task& task, double t) {
    model::integrate(model_, q_, t * v_, q_t_);
    model::forwardKinematics(model_, data_, q_t_, v_);
    model::centerOfMass(model_, data_);
    task.update(model_, data_, q_t_, v_);
  }
  const model::Model& model() const { return model_; }
  const model::Data& data() const { return data_; }
  const Eigen::VectorXd& v() const { return v_; }

 private:
  const model::Model& model_;
  model::Data data_;
  Eigen::VectorXd q_;
  Eigen::VectorXd v_;
  Eigen::VectorXd q_t_;
};

// Checks ė against the difference of e, J v against ė minus the target's part, and J̇q̇ against
// the difference of ė, for a task whose target moves by setTargetAt(t).
template <class SetTargetAt>
void expectDerivativesMatch(wbc::Task& task, Trajectory& trajectory, SetTargetAt setTargetAt,
                            bool check_second_order, const std::string& label) {
  auto at = [&](double t) {
    setTargetAt(t);
    trajectory.evaluate(task, t);
  };
  at(kStep);
  const Eigen::VectorXd e_plus = task.error();
  const Eigen::VectorXd e_dot_plus = task.errorRate();
  at(-kStep);
  const Eigen::VectorXd e_minus = task.error();
  const Eigen::VectorXd e_dot_minus = task.errorRate();
  at(0.0);
  const Eigen::VectorXd e_dot_fd = (e_plus - e_minus) / (2 * kStep);
  EXPECT_LT((task.errorRate() - e_dot_fd).norm(), kTolerance * (1.0 + e_dot_fd.norm()))
      << label << "\nė  " << task.errorRate().transpose() << "\nfd " << e_dot_fd.transpose();
  if (check_second_order) {
    const Eigen::VectorXd e_ddot_fd = (e_dot_plus - e_dot_minus) / (2 * kStep);
    EXPECT_LT((task.jdotQdot() - e_ddot_fd).norm(), kTolerance * (1.0 + e_ddot_fd.norm()))
        << label << "\nJ̇q̇ " << task.jdotQdot().transpose() << "\nfd  " << e_ddot_fd.transpose();
  }
}

Eigen::VectorXd randomState(std::mt19937& rng) {
  Eigen::VectorXd q = hrp4like().half_sitting;
  q.tail(hrp4like().model.njoints()) += 0.2 * gaussian(hrp4like().model.njoints(), rng);
  return q;
}

TEST(ImagePointTask, RateAndAccelerationMatchFiniteDifferencesForStaticAndMovingTargets) {
  const model::Model& model = hrp4like().model;
  std::mt19937 rng(51);
  for (int trial = 0; trial < 20; ++trial) {
    Trajectory trajectory(randomState(rng), gaussian(model.nv, rng));
    ImagePointTask task(model, hrp4like().camera.frame);
    trajectory.evaluate(task, 0.0);
    const model::SE3 X_world_camera = model::framePlacement(model, trajectory.data(), task.frame());
    const Eigen::Vector3d target = X_world_camera.actPoint(
        Eigen::Vector3d(0.3 * gaussian(1, rng)[0], 0.3 * gaussian(1, rng)[0], 1.5));
    const bool moving = trial % 2 == 1;
    const Eigen::Vector3d v_target =
        moving ? Eigen::Vector3d(gaussian(3, rng)) : Eigen::Vector3d::Zero();
    task.setDesired(Eigen::Vector2d(0.05, -0.02));
    expectDerivativesMatch(
        task, trajectory, [&](double t) { task.setTarget(target + t * v_target, v_target); }, true,
        "trial " + std::to_string(trial) + (moving ? " moving" : " static"));
    ASSERT_TRUE(task.targetInFront());
    // With a static target ė is L J v exactly.
    if (!moving) {
      EXPECT_LT((task.jacobian() * trajectory.v() - task.errorRate()).norm(), 1e-10);
    }
  }
}

TEST(ImagePointTask, IsInertForATargetBehindTheCamera) {
  const model::Model& model = hrp4like().model;
  Trajectory trajectory(hrp4like().half_sitting, Eigen::VectorXd::Zero(model.nv));
  ImagePointTask task(model, hrp4like().camera.frame);
  trajectory.evaluate(task, 0.0);
  const model::SE3 X = model::framePlacement(model, trajectory.data(), task.frame());
  task.setTarget(X.actPoint(Eigen::Vector3d(0.1, 0.0, -1.0)), Eigen::Vector3d::Zero());
  trajectory.evaluate(task, 0.0);
  EXPECT_FALSE(task.targetInFront());
  EXPECT_TRUE(task.jacobian().isZero());
  EXPECT_TRUE(task.error().isZero());
  EXPECT_TRUE(task.jdotQdot().allFinite());
}

TEST(PbvsTask, RateAndAccelerationMatchFiniteDifferences) {
  const model::Model& model = hrp4like().model;
  std::mt19937 rng(52);
  for (int trial = 0; trial < 20; ++trial) {
    Trajectory trajectory(randomState(rng), gaussian(model.nv, rng));
    PbvsTask task(model, hrp4like().right_hand);
    const Eigen::VectorXd r = gaussian(6, rng);
    const double angle = trial < 10 ? 1.0 : 2.8;  // include errors close to θ = π
    const model::SE3 X_world_target{
        Eigen::AngleAxisd(angle, r.head<3>().normalized()).toRotationMatrix(), r.tail<3>()};
    task.setGraspOffset({Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                         Eigen::Vector3d(0.0, 0.0, 0.05)});
    expectDerivativesMatch(
        task, trajectory, [&](double) { task.setTarget(X_world_target, model::Vector6d::Zero()); },
        true, "static trial " + std::to_string(trial));
    EXPECT_LT((task.jacobian() * trajectory.v() - task.errorRate()).norm(), 1e-9);
  }
}

TEST(PbvsTask, RateIncludesTheTargetsMotion) {
  const model::Model& model = hrp4like().model;
  std::mt19937 rng(53);
  for (int trial = 0; trial < 20; ++trial) {
    Trajectory trajectory(randomState(rng), gaussian(model.nv, rng));
    PbvsTask task(model, hrp4like().right_hand);
    const Eigen::VectorXd r = gaussian(6, rng);
    const model::SE3 X0{Eigen::AngleAxisd(1.0, r.head<3>().normalized()).toRotationMatrix(),
                        r.tail<3>()};
    const model::Vector6d twist = gaussian(6, rng);  // [ṗ; ω] in the world
    task.setGraspOffset({Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.02, 0.0, 0.05)});
    const auto poseAt = [&](double t) {
      const Eigen::Vector3d w = t * twist.tail<3>();
      return model::SE3{Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * X0.R,
                        X0.p + t * twist.head<3>()};
    };
    expectDerivativesMatch(
        task, trajectory, [&](double t) { task.setTarget(t == 0.0 ? X0 : poseAt(t), twist); },
        false, "moving trial " + std::to_string(trial));
  }
}

TEST(VisionTasks, UpdateDoesNotAllocate) {
  const model::Model& model = hrp4like().model;
  Trajectory trajectory(hrp4like().half_sitting, Eigen::VectorXd::Constant(model.nv, 0.1));
  ImagePointTask gaze(model, hrp4like().camera.frame);
  PbvsTask hand(model, hrp4like().right_hand);
  gaze.setTarget(Eigen::Vector3d(2.0, 0.0, 1.0), Eigen::Vector3d::Zero());
  trajectory.evaluate(gaze, 0.0);
  trajectory.evaluate(hand, 0.0);
  const testing::AllocationCounter counter;
  gaze.update(trajectory.model(), trajectory.data(), hrp4like().half_sitting, trajectory.v());
  hand.update(trajectory.model(), trajectory.data(), hrp4like().half_sitting, trajectory.v());
  EXPECT_EQ(counter.count(), 0U);
}

}  // namespace
}  // namespace servowalk::vision
