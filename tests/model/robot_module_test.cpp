#include "servowalk/model/robot_module.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>
#include <regex>

#include "scratch_directory.hpp"
#include "servowalk/config/load_error.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "shipped_robots.hpp"
#include "test_models.hpp"

namespace servowalk::model {
namespace {

// Writes a copy of the shipped hrp4like module, edited by `edit`, beside a copy of its URDF in
// a fresh temporary folder, and loads it.
RobotModule loadEditedModule(const std::function<std::string(std::string)>& edit) {
  const testing::ScratchDirectory dir(
      "servowalk_module_test", ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::copy_file(testing::robotPath("hrp4like/hrp4like.urdf"),
                             dir.path() / "hrp4like.urdf");
  testing::writeTextFile(dir.path() / "module.yaml",
                         edit(testing::readTextFile(testing::robotPath("hrp4like/module.yaml"))));
  return loadRobotModule((dir.path() / "module.yaml").string());
}

using Edit = std::function<std::string(std::string)>;

// The LoadError message of `load(edit)` ("" if none).
std::string errorOf(RobotModule (*load)(const Edit&), const Edit& edit) {
  try {
    (void)load(edit);
  } catch (const config::LoadError& e) {
    return e.what();
  }
  return "";
}

// The LoadError message of loading the edited module ("" if none).
std::string errorOfEditedModule(const Edit& edit) {
  return errorOf(loadEditedModule, edit);
}

// `text` with the first match of `pattern` replaced; a pattern that matches nothing fails the
// test, which would otherwise go on with the module unedited.
std::string replaced(const std::string& text, const std::string& pattern,
                     const std::string& replacement) {
  const std::regex regex(pattern);
  EXPECT_TRUE(std::regex_search(text, regex)) << "no match for " << pattern;
  return std::regex_replace(text, regex, replacement, std::regex_constants::format_first_only);
}

// jvrc1like's module, edited, in a scratch folder: its description's paths made absolute.
RobotModule loadEditedJvrc1like(const std::function<std::string(std::string)>& edit) {
  const testing::ScratchDirectory dir(
      "servowalk_module_test", ::testing::UnitTest::GetInstance()->current_test_info()->name());
  const std::string description = testing::robotPath("jvrc1like/jvrc1like_description");
  std::string text = testing::readTextFile(testing::robotPath("jvrc1like/module.yaml"));
  text = replaced(text, "urdf: jvrc1like_description", "urdf: " + description);
  text = replaced(text, "jvrc1like_description: jvrc1like_description",
                  "jvrc1like_description: " + description);
  testing::writeTextFile(dir.path() / "module.yaml", edit(text));
  return loadRobotModule((dir.path() / "module.yaml").string());
}

std::string errorOfEditedJvrc1like(const Edit& edit) {
  return errorOf(loadEditedJvrc1like, edit);
}
TEST(RobotModule, LoadsTheShippedModule) {
  const RobotModule module = loadRobotModule(testing::robotPath("hrp4like/module.yaml"));
  EXPECT_EQ(module.drives.size(), 34U);
  EXPECT_EQ(module.half_sitting.size(), module.model.nq);
  EXPECT_GT(module.model.armature.tail(34).minCoeff(), 0.0);
}

TEST(RobotModule, AcceptsAnUnchangedCopy) {
  EXPECT_EQ(errorOfEditedModule([](std::string s) { return s; }), "");
}

TEST(RobotModule, RejectsAJointAbsentFromTheUrdf) {
  const std::string message =
      errorOfEditedModule([](std::string s) { return replaced(s, "R_HIP_Y:", "R_HIP_X:"); });
  EXPECT_NE(message.find("R_HIP_X"), std::string::npos) << message;
  EXPECT_NE(message.find("module.yaml"), std::string::npos) << message;
}

// yaml-cpp keeps a key given twice and finds the first: the second would be silently ignored.
TEST(RobotModule, RejectsAKeyGivenTwice) {
  const std::string message =
      errorOfEditedModule([](const std::string& s) { return s + "\nfriction: 0.5\n"; });
  EXPECT_NE(message.find("friction: key given twice"), std::string::npos) << message;
  const std::string nested = errorOfEditedModule([](const std::string& s) {
    return replaced(s, "R_HIP_Y: \\{kp: 3000,", "R_HIP_Y: {kp: 3000, kp: 10,");
  });
  EXPECT_NE(nested.find("joints.R_HIP_Y.kp: key given twice"), std::string::npos) << nested;
}

TEST(RobotModule, RejectsAnUnknownKey) {
  const std::string message =
      errorOfEditedModule([](std::string s) { return s + "\nfrictoin: 0.5\n"; });
  EXPECT_NE(message.find("frictoin: unknown key"), std::string::npos) << message;
}

TEST(RobotModule, RejectsAValueOutOfRange) {
  const std::string message = errorOfEditedModule(
      [](std::string s) { return replaced(s, "friction: [0-9.]+", "friction: -3"); });
  EXPECT_NE(message.find("friction"), std::string::npos) << message;
}

TEST(RobotModule, RejectsMalformedYaml) {
  const std::string message =
      errorOfEditedModule([](std::string s) { return s + "\nfeet: [unclosed\n"; });
  EXPECT_NE(message.find("module.yaml"), std::string::npos) << message;
}

TEST(RobotModule, RejectsAMissingKey) {
  const std::string message =
      errorOfEditedModule([](std::string s) { return replaced(s, "\nfriction:", "\nfriction_:"); });
  EXPECT_NE(message.find("friction"), std::string::npos) << message;
}

TEST(RobotModule, RejectsAnUnknownFrame) {
  const std::string message = errorOfEditedModule(
      [](std::string s) { return replaced(s, "frame: r_sole", "frame: r_heel"); });
  EXPECT_NE(message.find("r_heel"), std::string::npos) << message;
}

// The sensors default to an IMU on the floating base's link and force/torque sensors at the
// soles; a module may place them elsewhere, a force/torque sensor only on its foot's body.
TEST(RobotModule, SensorsDefaultToTheBaseAndTheSoles) {
  const RobotModule& module = testing::hrp4like();
  EXPECT_EQ(module.model.frames[module.sensors.imu].body, 0);
  EXPECT_EQ(module.sensors.force_torque[0], module.left_foot.frame);
  EXPECT_EQ(module.sensors.force_torque[1], module.right_foot.frame);
}

TEST(RobotModule, RejectsAForceTorqueSensorOffItsFoot) {
  const std::string sensors =
      "\nsensors:\n  imu: {frame: torso}\n  force_torque:\n    left: {frame: l_sole}\n"
      "    right: {frame: R_KNEE_P_LINK}\n";
  const std::string message = errorOfEditedModule([&](std::string s) { return s + sensors; });
  EXPECT_NE(message.find("sensors.force_torque.right.frame"), std::string::npos) << message;
  EXPECT_EQ(errorOfEditedModule(
                [&](std::string s) { return s + replaced(sensors, "R_KNEE_P_LINK", "r_sole"); }),
            "");
}

// Frames by offset: a module names frames on a URDF link (or on a frame added before) so that the
// URDF needs no sole, palm or camera links, and they serve wherever a frame is named.
TEST(RobotModule, AddsFramesAtAnOffsetFromTheirParent) {
  const RobotModule module = loadEditedModule([](std::string s) {
    s = replaced(s, "left:  \\{frame: l_sole,", "left:  {frame: sole_left,");
    return s +
           "frames:\n  sole_left: {parent: l_sole}\n"
           "  tilted: {parent: r_hand_palm, xyz: [0.01, 0.02, 0.03], rpy: [0, 1.5707963267948966, "
           "0]}\n"
           "  on_tilted: {parent: tilted, xyz: [0.1, 0, 0]}\n";
  });
  const Model& model = module.model;
  const Frame& sole = model.frames[*model.findFrame("l_sole")];
  ASSERT_EQ(module.left_foot.frame, *model.findFrame("sole_left"));
  const Frame& added = model.frames[module.left_foot.frame];
  EXPECT_EQ(added.body, sole.body);
  EXPECT_TRUE(added.X_body_frame.p.isApprox(sole.X_body_frame.p));
  EXPECT_TRUE(added.X_body_frame.R.isApprox(sole.X_body_frame.R));
  const Frame& palm = model.frames[*model.findFrame("r_hand_palm")];
  const Frame& tilted = model.frames[*model.findFrame("tilted")];
  EXPECT_EQ(tilted.body, palm.body);
  const Eigen::Vector3d offset =
      palm.X_body_frame.R.transpose() * (tilted.X_body_frame.p - palm.X_body_frame.p);
  EXPECT_TRUE(offset.isApprox(Eigen::Vector3d(0.01, 0.02, 0.03)));
  // Pitch 90°: the frame's x axis is its parent's −z.
  const Eigen::Vector3d x_in_palm = palm.X_body_frame.R.transpose() * tilted.X_body_frame.R.col(0);
  EXPECT_TRUE(x_in_palm.isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
  // A frame on an added frame: 0.1 m along the tilted frame's x, its parent's −z.
  const Frame& chained = model.frames[*model.findFrame("on_tilted")];
  const Eigen::Vector3d chained_offset =
      palm.X_body_frame.R.transpose() * (chained.X_body_frame.p - tilted.X_body_frame.p);
  EXPECT_TRUE(chained_offset.isApprox(Eigen::Vector3d(0.0, 0.0, -0.1), 1e-12));
}

TEST(RobotModule, RejectsAnAddedFrameOnNoParentOrUnderATakenName) {
  const std::string no_parent = errorOfEditedModule(
      [](const std::string& s) { return s + "frames:\n  extra: {parent: nowhere}\n"; });
  EXPECT_NE(no_parent.find("frames.extra.parent"), std::string::npos) << no_parent;
  EXPECT_NE(no_parent.find("nowhere"), std::string::npos) << no_parent;
  const std::string taken = errorOfEditedModule(
      [](const std::string& s) { return s + "frames:\n  l_sole: {parent: torso}\n"; });
  EXPECT_NE(taken.find("frames.l_sole"), std::string::npos) << taken;
  EXPECT_EQ(taken.find('\n'), std::string::npos) << taken;
}

// A sole frame must lie on the bottom of its foot's collision shapes and face the floor: one
// 5 cm up (as a sole frame at the ankle would be) or upside down is a one-line error naming it.
TEST(RobotModule, RejectsASoleFrameOffTheSoleOrNotFacingTheFloor) {
  const auto withLeftSole = [](const std::string& frame) {
    return [frame](std::string s) {
      s = replaced(s, "left:  \\{frame: l_sole,", "left:  {frame: moved,");
      return s + "frames:\n  moved: " + frame + "\n";
    };
  };
  EXPECT_EQ(errorOfEditedModule(withLeftSole("{parent: l_sole, xyz: [0, 0, 0.004]}")), "");
  const std::string high = errorOfEditedModule(withLeftSole("{parent: l_sole, xyz: [0, 0, 0.05]}"));
  EXPECT_NE(high.find("feet.left.frame"), std::string::npos) << high;
  EXPECT_NE(high.find("50 mm above"), std::string::npos) << high;
  EXPECT_EQ(high.find('\n'), std::string::npos) << high;
  const std::string low = errorOfEditedModule(withLeftSole("{parent: l_sole, xyz: [0, 0, -0.02]}"));
  EXPECT_NE(low.find("20 mm below"), std::string::npos) << low;
  const std::string flipped =
      errorOfEditedModule(withLeftSole("{parent: l_sole, rpy: [3.141592653589793, 0, 0]}"));
  EXPECT_NE(flipped.find("does not face the floor"), std::string::npos) << flipped;
  EXPECT_NE(flipped.find("180 degrees"), std::string::npos) << flipped;
}

// A drive's `effort` and `velocity` replace the URDF's limits of that joint, others untouched.
TEST(RobotModule, ADrivesLimitsReplaceTheUrdfs) {
  const RobotModule& shipped = testing::hrp4like();
  const RobotModule module = loadEditedModule([](const std::string& s) {
    return replaced(s, "R_HIP_Y: \\{kp: 3000, kd: 60, armature: 0.08\\}",
                    "R_HIP_Y: {kp: 3000, kd: 60, armature: 0.08, effort: 55, velocity: 4.5}");
  });
  const int hip = *module.model.findJoint("R_HIP_Y");
  EXPECT_DOUBLE_EQ(module.model.tau_max[hip], 55.0);
  EXPECT_DOUBLE_EQ(module.model.v_max[hip], 4.5);
  EXPECT_NE(shipped.model.tau_max[hip], 55.0);
  const int knee = *module.model.findJoint("R_KNEE_P");
  EXPECT_DOUBLE_EQ(module.model.tau_max[knee], shipped.model.tau_max[knee]);
  EXPECT_NE(errorOfEditedModule([](const std::string& s) {
              return replaced(s, "R_HIP_Y: \\{kp: 3000, kd: 60, armature: 0.08\\}",
                              "R_HIP_Y: {kp: 3000, kd: 60, armature: 0.08, effort: -1}");
            }).find("joints.R_HIP_Y.effort"),
            std::string::npos);
}

// Locked joints are held at their angle and are no degree of freedom: the right hand's two
// finger joints locked at 30° and 0° leave 32 actuated joints, need no drive, and the finger's
// link sits where the URDF's joint at 30° puts it.
TEST(RobotModule, LockedJointsAreHeldAndNeedNoDrive) {
  const RobotModule& shipped = testing::hrp4like();
  const RobotModule module = loadEditedModule([](std::string s) {
    s = replaced(s, "  R_HAND_J0: \\{[^}]*\\}\\n", "");
    s = replaced(s, "  R_HAND_J1: \\{[^}]*\\}\\n", "");
    return s + "locked_joints: {R_HAND_J0: 0.5235987755982988, R_HAND_J1: 0}\n";  // 30°, 0
  });
  EXPECT_EQ(module.model.njoints(), shipped.model.njoints() - 2);
  EXPECT_EQ(module.drives.size(), shipped.drives.size() - 2);
  EXPECT_FALSE(module.model.findJoint("R_HAND_J0").has_value());
  // The locked link, in its parent link's frame, is the shipped model's at q = 30°.
  const int j0 = *shipped.model.findJoint("R_HAND_J0");
  const int child_body = shipped.model.joint_bodies[j0];
  const std::string child = shipped.model.body_names[child_body];
  const std::string parent = shipped.model.body_names[shipped.model.parents[child_body]];
  Eigen::VectorXd q = shipped.half_sitting;
  q[7 + j0] = 30.0 * std::numbers::pi / 180.0;
  Data data(shipped.model);
  forwardKinematics(shipped.model, data, q, Eigen::VectorXd::Zero(shipped.model.nv));
  const SE3 expected = data.oMi[shipped.model.parents[child_body]].inverse() * data.oMi[child_body];
  Data locked(module.model);
  forwardKinematics(module.model, locked, module.half_sitting,
                    Eigen::VectorXd::Zero(module.model.nv));
  const SE3 got = framePlacement(module.model, locked, *module.model.findFrame(parent)).inverse() *
                  framePlacement(module.model, locked, *module.model.findFrame(child));
  EXPECT_TRUE(got.p.isApprox(expected.p, 1e-12));
  EXPECT_TRUE(got.R.isApprox(expected.R, 1e-12));
  EXPECT_NEAR(module.model.totalMass(), shipped.model.totalMass(), 1e-9);
  // A locked joint the URDF does not have is a one-line error naming it.
  const std::string unknown = errorOfEditedModule(
      [](const std::string& s) { return s + "locked_joints: {NO_SUCH_JOINT: 0}\n"; });
  EXPECT_NE(unknown.find("NO_SUCH_JOINT"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("module.yaml: locked_joints.NO_SUCH_JOINT"), std::string::npos) << unknown;
}

// A mimic joint is its leader's function: a drive for it is an error that names the leader.
TEST(RobotModule, AMimicJointTakesNoDriveAndTheErrorNamesItsLeader) {
  const std::string message = errorOfEditedJvrc1like([](const std::string& s) {
    return s + "  r_finger2_joint: {kp: 90, kd: 1.8, armature: 0.008}\n";
  });
  EXPECT_NE(message.find("joints.r_finger2_joint"), std::string::npos) << message;
  EXPECT_NE(message.find("mimic joint of 'r_finger1_joint'"), std::string::npos) << message;
}

// `controller` gives the robot's own task gains; a task or a gain it does not know is an error
// naming the key.
TEST(RobotModule, ControllerKeyGivesTaskGains) {
  EXPECT_EQ(testing::hrp4like().task_gains.at("pelvis").weight, 0.0);
  const auto with = [](const std::string& controller) {
    return [controller](const std::string& s) {
      return replaced(s, "controller: \\{.*\\}", "controller: " + controller);
    };
  };
  const RobotModule module =
      loadEditedModule(with("{pelvis: {weight: 42}, posture: {stiffness: 2, weight: 0.5}}"));
  ASSERT_EQ(module.task_gains.count("pelvis"), 1U);
  EXPECT_FALSE(module.task_gains.at("pelvis").stiffness.has_value());
  EXPECT_EQ(module.task_gains.at("pelvis").weight, 42.0);
  EXPECT_EQ(module.task_gains.at("posture").stiffness, 2.0);
  const std::string task = errorOfEditedModule(with("{pelvic: {weight: 1}}"));
  EXPECT_NE(task.find("controller.pelvic"), std::string::npos) << task;
  const std::string gain = errorOfEditedModule(with("{pelvis: {wieght: 1}}"));
  EXPECT_NE(gain.find("controller.pelvis.wieght"), std::string::npos) << gain;
  const std::string range = errorOfEditedModule(with("{pelvis: {weight: -1}}"));
  EXPECT_NE(range.find("controller.pelvis.weight"), std::string::npos) << range;
}

}  // namespace
}  // namespace servowalk::model
