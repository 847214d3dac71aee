#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "servowalk/model/center_of_mass.hpp"
#include "servowalk/model/configuration.hpp"
#include "servowalk/model/crba.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/model/rnea.hpp"
#include "test_models.hpp"

namespace servowalk::model {
namespace {

// Every algorithm of the layer, as the controller's tick calls them.
void runAll(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
            const Eigen::VectorXd& a, Matrix6Xd& J, Eigen::VectorXd& q_next, Eigen::VectorXd& dv,
            Vector6d& sink) {
  forwardKinematics(model, data, q, v);
  crba(model, data);
  nonLinearEffects(model, data);
  centerOfMass(model, data);
  for (int f = 0; f < static_cast<int>(model.frames.size()); ++f) {
    frameJacobian(model, data, f, Reference::kLocal, J);
    frameJacobian(model, data, f, Reference::kLocalWorldAligned, J);
    sink += frameJdotQdot(model, data, f, Reference::kLocal);
    sink += frameJdotQdot(model, data, f, Reference::kLocalWorldAligned);
    sink += frameVelocity(model, data, f, Reference::kLocal);
    sink += framePlacement(model, data, f).actInvMotion(sink);
  }
  rnea(model, data, q, v, a);
  integrate(model, q, v, q_next);
  difference(model, q, q_next, dv);
}

TEST(ModelAllocation, NoAlgorithmAllocatesAfterDataIsBuilt) {
  const Model model = loadUrdf(testing::robotPath("hrp4like/hrp4like.urdf"));
  Data data(model);
  std::mt19937 rng(31);
  const Eigen::VectorXd q = randomConfiguration(model, rng);
  const Eigen::VectorXd v = Eigen::VectorXd::Constant(model.nv, 0.3);
  const Eigen::VectorXd a = Eigen::VectorXd::Constant(model.nv, -0.2);
  Matrix6Xd J(6, model.nv);
  Eigen::VectorXd q_next(model.nq);
  Eigen::VectorXd dv(model.nv);
  Vector6d sink = Vector6d::Zero();
  runAll(model, data, q, v, a, J, q_next, dv, sink);  // warm-up
  const testing::AllocationCounter counter;
  runAll(model, data, q, v, a, J, q_next, dv, sink);
  EXPECT_EQ(counter.count(), 0U);
  EXPECT_TRUE(sink.allFinite());
}

TEST(ModelAllocation, CounterSeesEigenAllocations) {
  const testing::AllocationCounter counter;
  Eigen::VectorXd allocated = Eigen::VectorXd::Zero(100);
  EXPECT_GE(counter.count(), 1U);
  EXPECT_EQ(allocated.size(), 100);
}

}  // namespace
}  // namespace servowalk::model
