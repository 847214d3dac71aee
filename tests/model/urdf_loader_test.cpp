#include "servowalk/model/urdf_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "servowalk/config/load_error.hpp"
#include "servowalk/model/data.hpp"
#include "servowalk/model/forward_kinematics.hpp"

namespace servowalk::model {
namespace {

constexpr const char* kInertial =
    "<inertial><mass value=\"2\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" "
    "ixz=\"0\" iyz=\"0\"/></inertial>";

std::string twoLinks(const std::string& child_inertial, const std::string& joint_type,
                     const std::string& extra = "") {
  return std::string("<robot name=\"r\"><link name=\"base\">") + kInertial +
         "</link><link name=\"arm\">" + child_inertial + "</link><joint name=\"j\" type=\"" +
         joint_type +
         "\"><parent link=\"base\"/><child link=\"arm\"/><axis xyz=\"0 1 0\"/>"
         "<limit lower=\"-1\" upper=\"1\" velocity=\"2\" effort=\"10\"/>" +
         extra + "</joint></robot>";
}

// The message of the LoadError thrown by parsing `xml`, or "" when nothing is thrown.
std::string errorOf(const std::string& xml) {
  try {
    (void)parseUrdf(xml, "test.urdf");
  } catch (const config::LoadError& e) {
    return e.what();
  }
  return "";
}

TEST(UrdfLoader, RejectsTextThatDoesNotParse) {
  const std::string message = errorOf("<robot name=\"r\"><link name=\"a\">");
  EXPECT_NE(message.find("test.urdf"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
}

TEST(UrdfLoader, RejectsAMissingFile) {
  EXPECT_THROW((void)loadUrdf("/nonexistent/robot.urdf"), config::LoadError);
}

TEST(UrdfLoader, RejectsAMovingLinkWithoutInertia) {
  const std::string message = errorOf(twoLinks("", "revolute"));
  EXPECT_NE(message.find("link 'arm'"), std::string::npos) << message;
  EXPECT_NE(message.find("needs mass"), std::string::npos) << message;
}

// The most common published pattern: a massless root base_link, the pelvis fixed to it (a chain
// of two fixed joints here), a zero-mass sensor frame, and top-level elements for other tools.
// The root body takes the pelvis's mass at the pelvis's place; every link stays a frame.
TEST(UrdfLoader, AMasslessRootTakesTheMassFixedToIt) {
  const std::string xml = std::string(R"(<robot name="r"><link name="base_link"/>)") +
                          R"(<link name="mount"/><link name="pelvis">)" + kInertial +
                          R"(</link>
<link name="imu"><inertial><mass value="0"/><inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial></link>
<link name="thigh">)" + kInertial +
                          R"(</link>
<joint name="f1" type="fixed"><parent link="base_link"/><child link="mount"/><origin xyz="0 0 0.1"/></joint>
<joint name="f2" type="fixed"><parent link="mount"/><child link="pelvis"/><origin xyz="0 0 0.2"/></joint>
<joint name="f3" type="fixed"><parent link="pelvis"/><child link="imu"/></joint>
<joint name="hip" type="revolute"><parent link="pelvis"/><child link="thigh"/><axis xyz="0 1 0"/>
  <limit lower="-1" upper="1" velocity="2" effort="10"/></joint>
<transmission name="t"><type>transmission_interface/SimpleTransmission</type><joint name="hip"/></transmission>
<gazebo reference="pelvis"><mu1>1</mu1></gazebo>
<sensor name="s" update_rate="100"><parent link="imu"/></sensor></robot>)";
  const Model model = parseUrdf(xml, "test.urdf");
  EXPECT_EQ(model.nbodies, 2);
  EXPECT_EQ(model.nv, 7);
  EXPECT_DOUBLE_EQ(model.inertias[0].mass, 2.0);
  EXPECT_TRUE(model.inertias[0].com.isApprox(Eigen::Vector3d(0.0, 0.0, 0.3)));
  for (const char* link : {"base_link", "mount", "pelvis", "imu"}) {
    ASSERT_TRUE(model.findFrame(link).has_value()) << link;
    EXPECT_EQ(model.frames[*model.findFrame(link)].body, 0) << link;
  }
  EXPECT_NEAR(model.frames[*model.findFrame("pelvis")].X_body_frame.p.z(), 0.3, 1e-12);
}

TEST(UrdfLoader, RejectsZeroAndNegativeMass) {
  for (const char* mass : {"0", "-1"}) {
    const std::string inertial = std::string("<inertial><mass value=\"") + mass +
                                 "\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" "
                                 "ixz=\"0\" iyz=\"0\"/></inertial>";
    const std::string message = errorOf(twoLinks(inertial, "revolute"));
    EXPECT_NE(message.find("link 'arm'"), std::string::npos) << mass << ": " << message;
  }
}

TEST(UrdfLoader, RejectsAnInertiaViolatingTheTriangleInequality) {
  const std::string inertial =
      "<inertial><mass value=\"1\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.5\" ixy=\"0\" "
      "ixz=\"0\" iyz=\"0\"/></inertial>";
  EXPECT_NE(errorOf(twoLinks(inertial, "revolute")).find("physically valid"), std::string::npos);
}

TEST(UrdfLoader, RejectsUnsupportedJoints) {
  EXPECT_NE(errorOf(twoLinks(kInertial, "planar")).find("joint 'j'"), std::string::npos);
  // Locked, too: a planar joint is no rotation about its normal.
  try {
    (void)parseUrdf(twoLinks(kInertial, "planar"), "test.urdf", {{"j", 0.5}});
    ADD_FAILURE() << "a locked planar joint loaded";
  } catch (const config::LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("unsupported joint type"), std::string::npos) << e.what();
  }
  EXPECT_NE(errorOf(twoLinks(kInertial, "revolute", "<mimic joint=\"j\"/>")).find("mimic"),
            std::string::npos);
}

// A mimic joint loads when locked (a hand's fingers, say), fused at its value.
// A base, a leader joint "lead" (base -> arm) and joint "j" (arm -> hand) with `mimic` inside.
std::string leaderAndMimic(const std::string& mimic, const std::string& limit =
                                                         "<limit lower=\"-1\" upper=\"1\" "
                                                         "velocity=\"2\" effort=\"10\"/>") {
  return std::string("<robot name=\"r\"><link name=\"base\">") + kInertial +
         "</link><link name=\"arm\">" + kInertial + "</link><link name=\"hand\">" + kInertial +
         "</link><joint name=\"lead\" type=\"revolute\"><parent link=\"base\"/><child "
         "link=\"arm\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" velocity=\"2\" "
         "effort=\"10\"/></joint><joint name=\"j\" type=\"revolute\"><parent "
         "link=\"arm\"/><child link=\"hand\"/><origin xyz=\"0.5 0 0\"/><axis xyz=\"0 1 0\"/>" +
         limit + mimic + "</joint></robot>";
}

// The mimic joint is no degree of freedom: its body shares the leader's dof, and forward
// kinematics turns it by multiplier · q + offset.
TEST(UrdfLoader, AMimicJointIsItsLeadersFunction) {
  const Model model = parseUrdf(
      leaderAndMimic(R"(<mimic joint="lead" multiplier="0.5" offset="0.1"/>)"), "test.urdf");
  EXPECT_EQ(model.nbodies, 3);
  EXPECT_EQ(model.njoints(), 1);
  EXPECT_EQ(model.nv, 7);
  EXPECT_EQ(model.jointName(0), "lead");
  EXPECT_FALSE(model.findJoint("j").has_value());
  const int hand = *model.findJointBody("j");
  EXPECT_EQ(model.mimic_leader[hand], *model.findJointBody("lead"));
  EXPECT_EQ(model.idx_v[hand], 6);
  EXPECT_DOUBLE_EQ(model.mimic_multiplier[hand], 0.5);
  EXPECT_DOUBLE_EQ(model.mimic_offset[hand], 0.1);
  // Both joints turn about y: the hand's pitch is q + (0.5 q + 0.1).
  Data data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  q[6] = 1.0;
  q[7] = 0.4;
  forwardKinematics(model, data, q, Eigen::VectorXd::Zero(model.nv));
  const double pitch = std::atan2(-data.oMi[hand].R(2, 0), data.oMi[hand].R(0, 0));
  EXPECT_NEAR(pitch, 0.4 + 0.5 * 0.4 + 0.1, 1e-12);
}

// The mimic's <limit> keeps it in range through its leader's: with multiplier 2, offset 0.2 and
// its own range [-1, 1], the leader may go over [-0.6, 0.4] only, and at half the speed.
TEST(UrdfLoader, AMimicJointsLimitsNarrowItsLeaders) {
  const Model model = parseUrdf(
      leaderAndMimic(R"(<mimic joint="lead" multiplier="2" offset="0.2"/>)"), "test.urdf");
  EXPECT_DOUBLE_EQ(model.q_lower[0], -0.6);
  EXPECT_DOUBLE_EQ(model.q_upper[0], 0.4);
  EXPECT_DOUBLE_EQ(model.v_max[0], 1.0);
  const std::string message =
      errorOf(leaderAndMimic(R"(<mimic joint="lead" multiplier="1" offset="3"/>)"));
  EXPECT_NE(message.find("joint 'j'"), std::string::npos) << message;
  EXPECT_NE(message.find("no range"), std::string::npos) << message;
}

// A continuous mimic joint needs no <limit> (urdfdom requires one of a revolute joint).
TEST(UrdfLoader, AMimicJointNeedsNoLimit) {
  std::string xml = leaderAndMimic(R"(<mimic joint="lead" multiplier="-1"/>)", "");
  const std::string mimic = R"(name="j" type="revolute")";
  xml.replace(xml.find(mimic), mimic.size(), R"(name="j" type="continuous")");
  const Model model = parseUrdf(xml, "test.urdf");
  EXPECT_EQ(model.njoints(), 1);
  EXPECT_DOUBLE_EQ(model.q_lower[0], -1.0);
}

TEST(UrdfLoader, RejectsAMimicOfAMissingOrFixedJointACycleOrAZeroMultiplier) {
  EXPECT_NE(errorOf(leaderAndMimic(R"(<mimic joint="nope"/>)")).find("'nope', which is not in"),
            std::string::npos);
  EXPECT_NE(errorOf(leaderAndMimic(R"(<mimic joint="j"/>)")).find("cycle"), std::string::npos);
  EXPECT_NE(errorOf(leaderAndMimic(R"(<mimic joint="lead" multiplier="0"/>)")).find("non-zero"),
            std::string::npos);
  std::string xml = leaderAndMimic(R"(<mimic joint="lead"/>)");
  xml.replace(xml.find(R"(name="lead" type="revolute")"), 27, R"(name="lead" type="fixed")");
  const std::string message = errorOf(xml);
  EXPECT_NE(message.find("joint 'j'"), std::string::npos) << message;
  EXPECT_NE(message.find("mimics fixed joint 'lead'"), std::string::npos) << message;
}

// A mimic joint whose leader is locked is held at multiplier · value + offset.
TEST(UrdfLoader, AMimicOfALockedJointIsLockedWithIt) {
  const Model model =
      parseUrdf(leaderAndMimic(R"(<mimic joint="lead" multiplier="0.5" offset="0.1"/>)"),
                "test.urdf", {{"lead", 0.4}});
  EXPECT_EQ(model.nbodies, 1);
  const Frame& hand = model.frames[*model.findFrame("hand")];
  const double pitch = std::atan2(-hand.X_body_frame.R(2, 0), hand.X_body_frame.R(0, 0));
  EXPECT_NEAR(pitch, 0.4 + 0.5 * 0.4 + 0.1, 1e-12);
}

// A mimic of a locked mimic is held with it, not with the actuated joint up the chain.
TEST(UrdfLoader, AMimicOfALockedMimicIsLockedWithIt) {
  std::string xml = leaderAndMimic(R"(<mimic joint="lead" multiplier="0.5"/>)");
  xml.replace(xml.find("</robot>"), 8,
              std::string("<link name=\"tip\">") + kInertial +
                  R"(</link><joint name="t" type="revolute"><parent link="hand"/>)"
                  R"(<child link="tip"/><axis xyz="0 1 0"/>)"
                  R"(<limit lower="-1" upper="1" velocity="2" effort="10"/>)"
                  R"(<mimic joint="j" multiplier="2"/></joint></robot>)");
  const Model model = parseUrdf(xml, "test.urdf", {{"j", 0.3}});
  EXPECT_EQ(model.njoints(), 1);  // lead
  EXPECT_EQ(model.nbodies, 2);    // base, arm (hand and tip fused to it)
  const Frame& tip = model.frames[*model.findFrame("tip")];
  const double pitch = std::atan2(-tip.X_body_frame.R(2, 0), tip.X_body_frame.R(0, 0));
  EXPECT_NEAR(pitch, 0.3 + 2.0 * 0.3, 1e-12);
}

// A locked joint, or a mimic locked with its leader, outside its own <limit> is an error.
TEST(UrdfLoader, RejectsALockedValueOutsideTheJointsLimit) {
  const std::string xml = leaderAndMimic(R"(<mimic joint="lead" multiplier="2"/>)");
  const auto lockedError = [&xml](const LockedJoints& locked) {
    try {
      (void)parseUrdf(xml, "test.urdf", locked);
    } catch (const config::LoadError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string own = lockedError({{"lead", 1.5}});
  EXPECT_NE(own.find("joint 'lead'"), std::string::npos) << own;
  EXPECT_NE(own.find("outside its <limit>"), std::string::npos) << own;
  const std::string mimic = lockedError({{"lead", 0.8}});  // j at 1.6
  EXPECT_NE(mimic.find("joint 'j'"), std::string::npos) << mimic;
}

TEST(UrdfLoader, RejectsAMimicJointsEmptyLimit) {
  const std::string message = errorOf(leaderAndMimic(
      R"(<mimic joint="lead"/>)", R"(<limit lower="0" upper="0" velocity="2" effort="10"/>)"));
  EXPECT_NE(message.find("joint 'j'"), std::string::npos) << message;
  EXPECT_NE(message.find("lower must be below upper"), std::string::npos) << message;
}

TEST(UrdfLoader, LoadsALockedMimicJoint) {
  const std::string xml = twoLinks(kInertial, "revolute", "<mimic joint=\"j\"/>");
  EXPECT_NE(errorOf(xml).find("cycle"), std::string::npos) << errorOf(xml);
  const Model model = parseUrdf(xml, "test.urdf", {{"j", 0.5}});
  EXPECT_EQ(model.nbodies, 1);
  EXPECT_EQ(model.njoints(), 0);
  EXPECT_DOUBLE_EQ(model.totalMass(), 4.0);
  // The arm turned by 0.5 rad about y: its frame's x axis is (cos 0.5, 0, −sin 0.5).
  const Frame& arm = model.frames[*model.findFrame("arm")];
  EXPECT_TRUE(
      arm.X_body_frame.R.col(0).isApprox(Eigen::Vector3d(std::cos(0.5), 0.0, -std::sin(0.5))));
}

TEST(UrdfLoader, FusesFixedLinksKeepingMassAndFrames) {
  const Model model = parseUrdf(twoLinks(kInertial, "fixed"), "test.urdf");
  EXPECT_EQ(model.nbodies, 1);
  EXPECT_EQ(model.nv, 6);
  EXPECT_DOUBLE_EQ(model.totalMass(), 4.0);
  ASSERT_TRUE(model.findFrame("arm").has_value());
  EXPECT_EQ(model.frames[*model.findFrame("arm")].body, 0);
}

TEST(UrdfLoader, ReadsJointsAndLimits) {
  const Model model = parseUrdf(twoLinks(kInertial, "revolute"), "test.urdf");
  EXPECT_EQ(model.nq, 8);
  EXPECT_EQ(model.nv, 7);
  ASSERT_TRUE(model.findJoint("j").has_value());
  EXPECT_EQ(*model.findJoint("j"), 0);
  EXPECT_FALSE(model.findJoint("nope").has_value());
  EXPECT_DOUBLE_EQ(model.q_lower[0], -1.0);
  EXPECT_DOUBLE_EQ(model.tau_max[0], 10.0);
  EXPECT_TRUE(model.joint_axes[1].isApprox(Eigen::Vector3d::UnitY()));
}

}  // namespace
}  // namespace servowalk::model
