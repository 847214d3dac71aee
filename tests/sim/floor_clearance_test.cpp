// The floor clearance of a geom against MuJoCo's own contact distance, and the fall detection it
// gives a scene whose robot meets the floor with its feet only.
#include "servowalk/sim/floor_clearance.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <random>

#include "contact_distance.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/model/standing_pose.hpp"
#include "servowalk/sim/foot_contacts.hpp"
#include "servowalk/sim/mjcf_writer.hpp"

namespace servowalk::sim {
namespace {

// A tilted floor and one free geom, with a 5 m margin so that MuJoCo reports the pair's
// contacts (and their distances) while the geom is still above the floor.
std::string oneGeomScene(const std::string& shape) {
  return "<mujoco><worldbody>"
         "<geom name=\"floor\" type=\"plane\" size=\"0 0 1\" pos=\"0.1 -0.2 0.05\" "
         "euler=\"0.2 -0.1 0.3\"/>"
         "<body name=\"b\"><freejoint/><geom name=\"g\" " +
         shape + " margin=\"5\"/></body></worldbody></mujoco>";
}

TEST(FloorClearanceTest, EqualsMuJoCosContactDistanceForEachShape) {
  const std::vector<std::string> shapes{
      "type=\"sphere\" size=\"0.07\"", "type=\"capsule\" size=\"0.04 0.12\"",
      "type=\"cylinder\" size=\"0.055 0.125\"", "type=\"box\" size=\"0.112 0.065 0.015\""};
  std::mt19937 random(7);
  std::uniform_real_distribution<double> height(-0.05, 0.4);
  for (const std::string& shape : shapes) {
    Simulation simulation(oneGeomScene(shape), shape);
    const mjModel* m = simulation.mujocoModel();
    mjData* d = simulation.mujocoData();
    const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
    const int geom = mj_name2id(m, mjOBJ_GEOM, "g");
    ASSERT_TRUE(hasFloorClearance(simulation, geom));
    for (int trial = 0; trial < 200; ++trial) {
      const Eigen::Quaterniond q = Eigen::Quaterniond::UnitRandom();
      d->qpos[0] = 0.3;
      d->qpos[1] = -0.1;
      d->qpos[2] = height(random);
      d->qpos[3] = q.w();
      d->qpos[4] = q.x();
      d->qpos[5] = q.y();
      d->qpos[6] = q.z();
      mj_forward(m, d);
      ASSERT_GT(d->ncon, 0) << shape;
      EXPECT_NEAR(floorClearance(simulation, floor, geom), testing::nearestContactDistance(d), 1e-9)
          << shape;
    }
  }
}

// The robot's base put at a height and a roll (rad), both soles' contacts ignored.
int otherContacts(const model::RobotModule& module, FloorCollision collision, double drop,
                  double roll) {
  SceneOptions options;
  options.floor_collision = collision;
  Simulation simulation(writeSceneMjcf(module, options), "scene");
  Eigen::VectorXd q = model::halfSittingOnFloor(module);
  q(2) -= drop;
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  q.segment<4>(3) = (tilt * Eigen::Quaterniond(Eigen::Vector4d(q.segment<4>(3)))).coeffs();
  simulation.setState(q, Eigen::VectorXd::Zero(module.model.nv));
  const model::Model& model = module.model;
  const FootContactSensor sensor(simulation, model.frames[module.left_foot.frame].body,
                                 model.frames[module.right_foot.frame].body);
  return sensor.measure(simulation).other_contacts;
}

TEST(FloorClearanceTest, FeetOnlySceneSeesTheSameFallsAsTheFullOne) {
  const model::RobotModule module =
      model::loadRobotModule(std::string(SERVOWALK_SOURCE_DIR) + "/robots/hrp4like/module.yaml");
  for (const FloorCollision collision : {FloorCollision::kAllGeoms, FloorCollision::kFeetOnly}) {
    const bool feet_only = collision == FloorCollision::kFeetOnly;
    EXPECT_EQ(otherContacts(module, collision, 0.0, 0.0), 0) << feet_only;
    EXPECT_GT(otherContacts(module, collision, 0.3, 0.0), 0) << feet_only;   // shins in the floor
    EXPECT_GT(otherContacts(module, collision, 0.55, 1.5), 0) << feet_only;  // lying on its side
    EXPECT_EQ(otherContacts(module, collision, -1.0, 0.0), 0) << feet_only;  // in the air
  }
}

TEST(FloorClearanceTest, FeetOnlySceneLeavesOnlyTheFeetToMuJoCo) {
  const model::RobotModule module =
      model::loadRobotModule(std::string(SERVOWALK_SOURCE_DIR) + "/robots/hrp4like/module.yaml");
  SceneOptions options;
  options.floor_collision = FloorCollision::kFeetOnly;
  const Simulation simulation(writeSceneMjcf(module, options), "scene");
  const mjModel* m = simulation.mujocoModel();
  const model::Model& model = module.model;
  const int left = model.frames[module.left_foot.frame].body + 1;
  const int right = model.frames[module.right_foot.frame].body + 1;
  for (int geom = 0; geom < m->ngeom; ++geom) {
    const int body = m->geom_bodyid[geom];
    const bool in_collisions = m->geom_contype[geom] != 0 || m->geom_conaffinity[geom] != 0;
    const bool collision_geom = m->geom_group[geom] != kVisualGeomGroup;
    EXPECT_EQ(in_collisions, collision_geom && (body == 0 || body == left || body == right))
        << mj_id2name(m, mjOBJ_GEOM, geom);
  }
}

TEST(FloorClearanceTest, AShapeItCannotMeasureIsAnErrorNamingTheGeom) {
  const std::string mjcf =
      "<mujoco><worldbody><geom name=\"floor\" type=\"plane\" size=\"0 0 1\"/>"
      "<body name=\"root\" pos=\"0 0 1\"><freejoint/>"
      "<geom name=\"egg\" type=\"ellipsoid\" size=\"0.1 0.2 0.3\" contype=\"0\" conaffinity=\"0\"/>"
      "<body name=\"left\"><geom type=\"box\" size=\"0.1 0.05 0.01\"/></body>"
      "<body name=\"right\"><geom type=\"box\" size=\"0.1 0.05 0.01\"/></body>"
      "</body></worldbody></mujoco>";
  const Simulation simulation(mjcf, "egg scene");
  try {
    const FootContactSensor sensor(simulation, 1, 2);
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("'egg'"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace servowalk::sim
