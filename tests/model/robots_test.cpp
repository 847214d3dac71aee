// The shipped robot descriptions: hrp4like against the published HRP-4 figures (Kaneko et al.
// 2011: 1.51 m, 39 kg, 34 DoF; robots/hrp4like/README.md), biped12, and jvrc1like, a full-size
// humanoid packaged as published descriptions are (robots/jvrc1like/README.md).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>

#include "servowalk/model/center_of_mass.hpp"
#include "servowalk/model/configuration.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/model/robot_module.hpp"
#include "shipped_robots.hpp"
#include "test_models.hpp"

namespace servowalk::model {
namespace {

// Highest point of any collision or visual shape (m, world z) in the current placement.
double topOfGeometry(const Model& model, const Data& data) {
  double top = -1e9;
  for (const Geometry& g : model.geometries) {
    const SE3 X = data.oMi[g.body] * g.X_body_geom;
    Eigen::Vector3d half = g.size / 2;
    if (g.shape == Geometry::Shape::kSphere) {
      half = Eigen::Vector3d::Constant(g.size.x());
    } else if (g.shape == Geometry::Shape::kCylinder) {
      half = Eigen::Vector3d(g.size.x(), g.size.x(), g.size.y() / 2);
    }
    top = std::max(top, X.p.z() + (X.R.cwiseAbs() * half).z());
  }
  return top;
}

TEST(Hrp4Like, HasTheThirtyFourHrp4Joints) {
  const std::set<std::string> expected = {
      "R_HIP_Y",      "R_HIP_R",      "R_HIP_P",   "R_KNEE_P",  "R_ANKLE_P",    "R_ANKLE_R",
      "L_HIP_Y",      "L_HIP_R",      "L_HIP_P",   "L_KNEE_P",  "L_ANKLE_P",    "L_ANKLE_R",
      "CHEST_P",      "CHEST_Y",      "NECK_Y",    "NECK_P",    "R_SHOULDER_P", "R_SHOULDER_R",
      "R_SHOULDER_Y", "R_ELBOW_P",    "R_WRIST_Y", "R_WRIST_P", "R_WRIST_R",    "L_SHOULDER_P",
      "L_SHOULDER_R", "L_SHOULDER_Y", "L_ELBOW_P", "L_WRIST_Y", "L_WRIST_P",    "L_WRIST_R",
      "R_HAND_J0",    "R_HAND_J1",    "L_HAND_J0", "L_HAND_J1"};
  const Model& model = testing::hrp4like().model;
  const std::set<std::string> actual(model.joint_names.begin() + 1, model.joint_names.end());
  EXPECT_EQ(actual, expected);
}

TEST(Hrp4Like, MassAndHeightMatchHrp4) {
  const Model& model = testing::hrp4like().model;
  EXPECT_NEAR(model.totalMass(), 39.0, 1.0);
  Data data(model);
  const Eigen::VectorXd q = neutralConfiguration(model);
  forwardKinematics(model, data, q, Eigen::VectorXd::Zero(model.nv));
  const double sole_z = framePlacement(model, data, testing::hrp4like().right_foot.frame).p.z();
  EXPECT_NEAR(topOfGeometry(model, data) - sole_z, 1.51, 0.02);
}

TEST(Hrp4Like, HalfSittingStandsOnBothSolesWithThePelvisAtHrp4Height) {
  const RobotModule& module = testing::hrp4like();
  const Model& model = module.model;
  Data data(model);
  forwardKinematics(model, data, module.half_sitting, Eigen::VectorXd::Zero(model.nv));
  centerOfMass(model, data);
  const SE3 left = framePlacement(model, data, module.left_foot.frame);
  const SE3 right = framePlacement(model, data, module.right_foot.frame);
  EXPECT_NEAR(left.p.z(), right.p.z(), 1e-9);
  EXPECT_NEAR(-left.p.z(), 0.747, 0.02);  // pelvis height above the soles
  // The published half-sitting angles (hip -22.1, knee 41.1, ankle -18.9 deg) sum to 0.1 deg, so
  // the soles are that far from flat.
  EXPECT_LT(Eigen::AngleAxisd(left.R).angle(), 0.11 * std::numbers::pi / 180);
  // The CoM lies above the support polygon, near the middle of the feet.
  const Eigen::Vector3d mid = (left.p + right.p) / 2;
  EXPECT_LT(std::abs(data.p_world_com.x() - mid.x()), 0.03);
  EXPECT_LT(std::abs(data.p_world_com.y() - mid.y()), 0.01);
}

TEST(Hrp4Like, SoleSizeMatchesHrp4AndTheFootGeometry) {
  const RobotModule& module = testing::hrp4like();
  EXPECT_DOUBLE_EQ(module.right_foot.length, 0.224);
  EXPECT_DOUBLE_EQ(module.right_foot.width, 0.13);
  const Model& model = module.model;
  const int foot_body = model.frames[module.right_foot.frame].body;
  bool found = false;
  for (const Geometry& g : model.geometries) {
    if (g.collision && g.body == foot_body && g.shape == Geometry::Shape::kBox) {
      found = found || (std::abs(g.size.x() - 0.224) < 1e-9 && std::abs(g.size.y() - 0.13) < 1e-9);
    }
  }
  EXPECT_TRUE(found) << "no 0.224 x 0.13 collision box on the right foot";
}

TEST(Hrp4Like, CameraLooksForwardWithImageYDown) {
  const RobotModule& module = testing::hrp4like();
  const Model& model = module.model;
  Data data(model);
  forwardKinematics(model, data, module.half_sitting, Eigen::VectorXd::Zero(model.nv));
  const Eigen::Matrix3d R = framePlacement(model, data, module.camera.frame).R;
  EXPECT_GT(R.col(2).x(), 0.7);   // optical axis forward (+x), pitched down at most 45°
  EXPECT_LT(R.col(2).z(), 0.0);   // ... and down
  EXPECT_LT(R.col(1).z(), -0.5);  // image y points down
  EXPECT_LT(R.col(0).y(), -0.9);  // image x points to the robot's right
  EXPECT_EQ(module.camera.width, 640);
  EXPECT_EQ(module.camera.height, 480);
}

TEST(Hrp4Like, LimitsArePlausible) {
  const Model& model = testing::hrp4like().model;
  for (int j = 0; j < model.njoints(); ++j) {
    EXPECT_LT(model.q_lower[j], model.q_upper[j]) << model.jointName(j);
    EXPECT_GT(model.v_max[j], 0.5) << model.jointName(j);
    EXPECT_LT(model.v_max[j], 20.0) << model.jointName(j);
    EXPECT_GT(model.tau_max[j], 0.1) << model.jointName(j);
    EXPECT_LT(model.tau_max[j], 400.0) << model.jointName(j);
  }
}

TEST(Biped12, LoadsAsASecondDifferentRobot) {
  const RobotModule module = loadRobotModule(testing::robotPath("biped12/module.yaml"));
  EXPECT_EQ(module.model.njoints(), 12);
  EXPECT_EQ(module.drives.size(), 12U);
  EXPECT_FALSE(module.model.findJoint("R_HIP_Y").has_value());
}

// jvrc1like's URDF is loaded as it is, given only its module: a massless root, meshes in four
// formats through package://, mimic fingers (one locked with its leader), frames by offset and
// placeholder limits that the module's drives replace.
class Jvrc1Like : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    module_ = new RobotModule(loadRobotModule(testing::robotPath("jvrc1like/module.yaml")));
  }
  static void TearDownTestSuite() {
    delete module_;
    module_ = nullptr;
  }
  static const RobotModule& module() { return *module_; }

 private:
  static inline const RobotModule* module_ = nullptr;
};

TEST_F(Jvrc1Like, HasAFullSizeMassAndHeight) {
  const Model& model = module().model;
  EXPECT_NEAR(model.totalMass(), 62.0, 2.0);
  // The massless root base_link took the mass of the pelvis fixed to it.
  EXPECT_EQ(model.body_names[0], "base_link");
  EXPECT_EQ(model.frames[*model.findFrame("pelvis")].body, 0);
  EXPECT_NEAR(model.inertias[0].mass, 8.5, 1e-9);
  Data data(model);
  forwardKinematics(model, data, neutralConfiguration(model), Eigen::VectorXd::Zero(model.nv));
  const double sole_z = framePlacement(model, data, module().right_foot.frame).p.z();
  const double head_z = framePlacement(model, data, *model.findFrame("head_link")).p.z();
  EXPECT_GT(head_z - sole_z, 1.45);  // the head link's origin, at the neck, of a 1.71 m robot
}

TEST_F(Jvrc1Like, FingersAreMimicJointsOfTheirLeaderOrLockedWithIt) {
  const Model& model = module().model;
  EXPECT_EQ(model.njoints(), 31);
  EXPECT_EQ(module().drives.size(), 31U);
  ASSERT_TRUE(model.findJoint("r_finger1_joint").has_value());
  const int leader = model.joint_bodies[*model.findJoint("r_finger1_joint")];
  const int finger2 = *model.findJointBody("r_finger2_joint");
  const int tip = *model.findJointBody("r_finger2_tip_joint");
  EXPECT_EQ(model.mimic_leader[finger2], leader);
  EXPECT_EQ(model.mimic_leader[tip], leader);  // a mimic of a mimic resolves to the leader
  EXPECT_DOUBLE_EQ(model.mimic_multiplier[finger2], -1.0);
  EXPECT_DOUBLE_EQ(model.mimic_multiplier[tip], -0.8);
  // The left hand's leader is locked: its mimics are fused with it, no body of their own.
  EXPECT_FALSE(model.findJointBody("l_finger1_joint").has_value());
  EXPECT_FALSE(model.findJointBody("l_finger2_joint").has_value());
  EXPECT_TRUE(model.findFrame("l_finger2_tip_link").has_value());
}

TEST_F(Jvrc1Like, TheModuleReplacesThePlaceholderLimits) {
  const Model& model = module().model;
  EXPECT_DOUBLE_EQ(model.tau_max[*model.findJoint("r_knee_joint")], 300.0);
  EXPECT_DOUBLE_EQ(model.tau_max[*model.findJoint("neck_yaw_joint")], 20.0);
  EXPECT_DOUBLE_EQ(model.v_max[*model.findJoint("waist_yaw_joint")], 4.0);
}

TEST_F(Jvrc1Like, EveryGeometryIsAMeshOfOneOfFourFormatsFromItsPackage) {
  std::set<std::string> extensions;
  for (const Geometry& g : module().model.geometries) {
    ASSERT_EQ(g.shape, Geometry::Shape::kMesh) << g.name;
    EXPECT_TRUE(std::filesystem::exists(g.mesh_file)) << g.mesh_file;
    EXPECT_NE(g.mesh_file.string().find("jvrc1like_description/meshes"), std::string::npos);
    extensions.insert(g.mesh_file.extension().string());
  }
  EXPECT_EQ(extensions, (std::set<std::string>{".dae", ".obj", ".stl"}));
}

// The soles, palms and camera are the module's frames by offset, the sole on the foot mesh's
// bottom face and the camera looking forward with image y down, as the mission needs.
TEST_F(Jvrc1Like, SolePalmAndCameraAreFramesByOffset) {
  const RobotModule& m = module();
  const Model& model = m.model;
  EXPECT_EQ(model.frames[m.right_foot.frame].name, "r_sole");
  EXPECT_EQ(model.frames[m.right_hand].name, "r_palm");
  Data data(model);
  forwardKinematics(model, data, m.half_sitting, Eigen::VectorXd::Zero(model.nv));
  const SE3 left = framePlacement(model, data, m.left_foot.frame);
  const SE3 right = framePlacement(model, data, m.right_foot.frame);
  EXPECT_NEAR(left.p.z(), right.p.z(), 1e-9);
  EXPECT_GT(left.R.col(2).z(), std::cos(0.01));
  // At q = 0 the optical axis is pitched 30° down, image x to the robot's right, y down.
  forwardKinematics(model, data, neutralConfiguration(model), Eigen::VectorXd::Zero(model.nv));
  const Eigen::Matrix3d R = framePlacement(model, data, m.camera.frame).R;
  const double a = std::numbers::pi / 6.0;
  EXPECT_TRUE(R.col(2).isApprox(Eigen::Vector3d(std::cos(a), 0.0, -std::sin(a)), 1e-9));
  EXPECT_TRUE(R.col(0).isApprox(Eigen::Vector3d(0.0, -1.0, 0.0), 1e-9));
}

}  // namespace
}  // namespace servowalk::model
