// Mesh geometry in the MuJoCo scene: files converted where MuJoCo cannot read them, meshes'
// floor clearance against MuJoCo's contact distance, and a robot with mesh feet standing on the
// soles the module gives.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>

#include "contact_distance.hpp"
#include "mesh_fixtures.hpp"
#include "scratch_directory.hpp"
#include "servowalk/config/load_error.hpp"
#include "servowalk/model/mesh_vertices.hpp"
#include "servowalk/model/standing_pose.hpp"
#include "servowalk/model/urdf_loader.hpp"
#include "servowalk/sim/floor_clearance.hpp"
#include "servowalk/sim/foot_contacts.hpp"
#include "servowalk/sim/mesh_files.hpp"
#include "servowalk/sim/mjcf_writer.hpp"
#include "servowalk/sim/position_control.hpp"

namespace servowalk::sim {
namespace {

namespace fs = std::filesystem;
using testing::ScratchDirectory;

// A one-link model whose visuals are the given mesh files, in `dir`.
model::Model meshLinks(const fs::path& dir, const std::vector<std::string>& files) {
  return model::parseUrdf(testing::meshLinkUrdf(files), (dir / "r.urdf").string());
}

TEST(MeshFiles, HandsStlAndObjToMuJoCoAndConvertsCollada) {
  const ScratchDirectory scratch("servowalk_mesh_scene_test", "convert");
  const Eigen::Vector3d size(0.2, 0.1, 0.04);
  const Eigen::Vector3d centre(0.01, -0.02, 0.03);
  // The COLLADA file in millimetres, Z up, its centre in the node's transform.
  testing::writeBoxFiles(scratch.path(), size, centre);
  const model::Model model =
      meshLinks(scratch.path(), {"box.stl", "box.obj", "box.dae", "box.dae"});
  const std::vector<fs::path> files = prepareMeshFiles(model, scratch.path() / "cache");
  ASSERT_EQ(files.size(), 4U);
  EXPECT_EQ(files[1], scratch.path() / "box.obj");
  // ASCII STL and COLLADA: converted to binary STL, once per file.
  for (const int i : {0, 2}) {
    EXPECT_EQ(files[i].parent_path(), scratch.path() / "cache");
    EXPECT_EQ(files[i].extension(), ".stl");
    // The same box in metres.
    for (const Eigen::Vector3d& vertex : model::readMeshVertices(files[i])) {
      const Eigen::Vector3d from_centre = (vertex - centre).cwiseAbs();
      EXPECT_LT((from_centre - size / 2).norm(), 1e-6) << vertex.transpose();
    }
  }
  EXPECT_NE(files[0], files[2]);
  EXPECT_EQ(files[3], files[2]);
  // A binary STL is used as it is.
  fs::copy_file(files[2], scratch.path() / "binary.stl");
  EXPECT_EQ(
      prepareMeshFiles(meshLinks(scratch.path(), {"binary.stl"}), scratch.path() / "cache")[0],
      scratch.path() / "binary.stl");
  // MuJoCo reads every one (the oracle scene converts into the system's temporary directory).
  const Simulation simulation(writeOracleMjcf(model), "mesh scene");
  EXPECT_EQ(simulation.mujocoModel()->nmesh, 4);
}

TEST(MeshFiles, AnUnreadableMeshNamesTheGeometryAndTheFile) {
  const ScratchDirectory scratch("servowalk_mesh_scene_test", "unreadable");
  testing::writeTextFile(scratch.path() / "broken.stl", "solid x\nfacet oops\n");
  const model::Model model = meshLinks(scratch.path(), {"broken.stl"});
  try {
    (void)prepareMeshFiles(model, scratch.path() / "cache");
    FAIL() << "no error";
  } catch (const config::LoadError& e) {
    EXPECT_TRUE(testing::isOneLineNaming(e.what(), {"r.urdf", "base/visual/0", "broken.stl"}))
        << e.what();
  }
}

TEST(MeshFloorClearance, EqualsMuJoCosContactDistance) {
  const ScratchDirectory scratch("servowalk_mesh_scene_test", "clearance");
  testing::writeBoxObj(scratch.path() / "box.obj", Eigen::Vector3d(0.22, 0.13, 0.03),
                       Eigen::Vector3d(0.02, -0.01, 0.05));
  const std::string scene =
      "<mujoco><asset><mesh name=\"m\" file=\"" + (scratch.path() / "box.obj").string() +
      "\"/></asset><worldbody><geom name=\"floor\" type=\"plane\" size=\"0 0 1\" pos=\"0.1 -0.2 "
      "0.05\" euler=\"0.2 -0.1 0.3\"/><body name=\"b\"><freejoint/><geom name=\"g\" "
      "type=\"mesh\" mesh=\"m\" pos=\"0.01 0.02 -0.03\" euler=\"0.3 0.2 0.1\" margin=\"5\"/>"
      "</body></worldbody></mujoco>";
  Simulation simulation(scene, "mesh scene");
  const mjModel* m = simulation.mujocoModel();
  mjData* d = simulation.mujocoData();
  const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
  const int geom = mj_name2id(m, mjOBJ_GEOM, "g");
  ASSERT_TRUE(hasFloorClearance(simulation, geom));
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Quaterniond q = Eigen::Quaterniond::UnitRandom();
    const double qpos[7] = {0.3, -0.1, -0.05 + 0.004 * trial, q.w(), q.x(), q.y(), q.z()};
    std::copy(qpos, qpos + 7, d->qpos);
    mj_forward(m, d);
    ASSERT_GT(d->ncon, 0);
    EXPECT_NEAR(floorClearance(simulation, floor, geom), testing::nearestContactDistance(d), 1e-6);
  }
}

// A copy of hrp4like whose feet's collision boxes are one COLLADA mesh (in millimetres) in a
// package found through the module's package_paths: a box with the same bottom but 36 mm longer
// and 20 mm wider than the sole.
fs::path hrp4likeWithMeshFeet(const fs::path& dir) {
  fs::create_directories(dir / "description/meshes");
  testing::writeBoxCollada(dir / "description/meshes/foot.dae", Eigen::Vector3d(260, 150, 30),
                           Eigen::Vector3d::Zero(), 0.001);
  return testing::writeHrp4likeWithMeshFeet(dir, "package://feet/meshes/foot.dae",
                                            "\npackage_paths: {feet: description}\n");
}

// What meets the floor after standing 1 s in half-sitting: the feet's normal forces (N), the
// contact points (m, world), sorted, and the floating base's height (m).
struct Standing {
  std::array<double, 2> forces{};
  double base_z = 0.0;
  std::vector<Eigen::Vector3d> contacts;
};

Standing standOneSecond(const model::RobotModule& module, const SceneOptions& options) {
  Simulation simulation(writeSceneMjcf(module, options), "scene");
  const int n = module.model.njoints();
  const Eigen::VectorXd q0 = model::halfSittingOnFloor(module);
  simulation.setState(q0, Eigen::VectorXd::Zero(module.model.nv));
  PositionControl control(module);
  EXPECT_EQ(control.hold(simulation, q0.tail(n), Eigen::VectorXd::Zero(n), 1000).status,
            StepStatus::kOk);
  const FootContactSensor sensor(simulation, module.model.frames[module.left_foot.frame].body,
                                 module.model.frames[module.right_foot.frame].body);
  const FloorContacts contacts = sensor.measure(simulation);
  EXPECT_EQ(contacts.other_contacts, 0);
  Eigen::VectorXd q(module.model.nq);
  Eigen::VectorXd v(module.model.nv);
  simulation.state(q, v);
  Standing out{{contacts.left.normalForce(), contacts.right.normalForce()}, q[2], {}};
  const mjData* d = simulation.mujocoData();
  for (int i = 0; i < d->ncon; ++i) {
    out.contacts.emplace_back(d->contact[i].pos[0], d->contact[i].pos[1], d->contact[i].pos[2]);
  }
  std::sort(out.contacts.begin(), out.contacts.end(), [](const auto& a, const auto& b) {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end());
  });
  return out;
}

TEST(MeshScene, MeshFeetStandOnTheModulesSoles) {
  const ScratchDirectory scratch("servowalk_mesh_scene_test", "feet");
  const model::RobotModule meshed = model::loadRobotModule(hrp4likeWithMeshFeet(scratch.path()));
  const model::RobotModule boxed = model::loadRobotModule(
      (fs::path(SERVOWALK_SOURCE_DIR) / "robots/hrp4like/module.yaml").string());
  for (const FloorCollision collision : {FloorCollision::kAllGeoms, FloorCollision::kFeetOnly}) {
    SceneOptions options;
    options.floor_collision = collision;
    options.mesh_cache_dir = scratch.path() / "cache";
    const std::string mjcf = writeSceneMjcf(meshed, options);
    EXPECT_NE(mjcf.find("type=\"mesh\""), std::string::npos);
    EXPECT_NE(mjcf.find("l_sole/sole_box"), std::string::npos);
    // The box under the module's sole, not the larger mesh, meets the floor as the foot's box
    // did: the same contacts and forces, up to a few ppm (MuJoCo's solver iterates over the
    // contacts in the geoms' order, which the sole box changes).
    const Standing on_meshes = standOneSecond(meshed, options);
    const Standing on_boxes = standOneSecond(boxed, options);
    EXPECT_NEAR(on_meshes.base_z, on_boxes.base_z, 1e-5);
    ASSERT_EQ(on_meshes.contacts.size(), on_boxes.contacts.size());
    for (std::size_t i = 0; i < on_boxes.contacts.size(); ++i) {
      EXPECT_LT((on_meshes.contacts[i] - on_boxes.contacts[i]).norm(), 1e-4);
    }
    for (int side = 0; side < 2; ++side) {
      EXPECT_GT(on_meshes.forces[side], 100.0);
      EXPECT_NEAR(on_meshes.forces[side], on_boxes.forces[side], 1e-4 * on_boxes.forces[side]);
    }
  }
}

}  // namespace
}  // namespace servowalk::sim
