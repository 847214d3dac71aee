// Mesh geometry: URIs resolved as ROS tools do, mesh files read with their units and node
// transforms, meshes in URDFs and the sole check on a mesh foot.
#include <gtest/gtest.h>

#include <algorithm>

#include "mesh_fixtures.hpp"
#include "scratch_directory.hpp"
#include "servowalk/config/load_error.hpp"
#include "servowalk/model/mesh_path.hpp"
#include "servowalk/model/mesh_vertices.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/model/urdf_loader.hpp"

namespace servowalk::model {
namespace {

namespace fs = std::filesystem;
using testing::ScratchDirectory;

std::string errorOfResolving(const std::string& uri, const fs::path& urdf_dir,
                             const PackagePaths& packages, const std::string& ros_path) {
  try {
    (void)resolveMeshPath(uri, urdf_dir, packages, ros_path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(MeshPath, ResolvesPackageFileAndRelativeUris) {
  const ScratchDirectory scratch("servowalk_mesh_test", "resolve");
  const fs::path root = scratch.path();
  fs::create_directories(root / "ws/my_robot/meshes");
  fs::create_directories(root / "elsewhere/meshes");
  fs::create_directories(root / "urdf");
  for (const fs::path& file :
       {root / "ws/my_robot/meshes/a.stl", root / "elsewhere/meshes/a.stl", root / "urdf/b.stl"}) {
    testing::writeBoxStl(file, Eigen::Vector3d::Ones());
  }
  const PackagePaths packages{{"other", root / "elsewhere"}};
  const std::string ros_path = "/nonexistent:" + (root / "ws").string();
  EXPECT_EQ(resolveMeshPath("package://my_robot/meshes/a.stl", root / "urdf", packages, ros_path),
            root / "ws/my_robot/meshes/a.stl");
  // An entry of ROS_PACKAGE_PATH that is the package itself.
  EXPECT_EQ(resolveMeshPath("package://my_robot/meshes/a.stl", root / "urdf", {},
                            (root / "ws/my_robot").string()),
            root / "ws/my_robot/meshes/a.stl");
  // The module's package_paths come before ROS_PACKAGE_PATH.
  const PackagePaths override{{"my_robot", root / "elsewhere"}};
  EXPECT_EQ(resolveMeshPath("package://my_robot/meshes/a.stl", root / "urdf", override, ros_path),
            root / "elsewhere/meshes/a.stl");
  EXPECT_EQ(resolveMeshPath("package://other/meshes/a.stl", root / "urdf", packages, ""),
            root / "elsewhere/meshes/a.stl");
  EXPECT_EQ(resolveMeshPath("file://" + (root / "urdf/b.stl").string(), "/", {}, ""),
            root / "urdf/b.stl");
  EXPECT_EQ(resolveMeshPath("b.stl", root / "urdf", {}, ""), root / "urdf/b.stl");
  EXPECT_EQ(resolveMeshPath("../urdf/b.stl", root / "urdf", {}, ""), root / "urdf/b.stl");
}

TEST(MeshPath, ErrorsSayWhatIsMissing) {
  const ScratchDirectory scratch("servowalk_mesh_test", "errors");
  const fs::path root = scratch.path();
  fs::create_directories(root / "pkg");
  const std::string unknown =
      errorOfResolving("package://nowhere/a.stl", root, {{"pkg", root / "pkg"}}, "/opt/ros");
  EXPECT_NE(unknown.find("package 'nowhere'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("/opt/ros"), std::string::npos) << unknown;
  const std::string missing =
      errorOfResolving("package://pkg/a.stl", root, {{"pkg", root / "pkg"}}, "");
  EXPECT_NE(missing.find("package://pkg/a.stl"), std::string::npos) << missing;
  EXPECT_NE(missing.find((root / "pkg/a.stl").string()), std::string::npos) << missing;
  EXPECT_NE(errorOfResolving("package://a.stl", root, {}, "").find("not package://NAME/PATH"),
            std::string::npos);
  EXPECT_NE(errorOfResolving("file:///nonexistent/x.dae", root, {}, "").find("no such file"),
            std::string::npos);
}

// The box's extremes among a file's vertices.
std::pair<Eigen::Vector3d, Eigen::Vector3d> bounds(const std::vector<Eigen::Vector3d>& vertices) {
  Eigen::Vector3d low = vertices.front();
  Eigen::Vector3d high = vertices.front();
  for (const Eigen::Vector3d& v : vertices) {
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
  }
  return {low, high};
}

TEST(MeshVertices, ReadsStlObjAndColladaInMetres) {
  const ScratchDirectory scratch("servowalk_mesh_test", "read");
  const Eigen::Vector3d size(0.2, 0.1, 0.04);
  const Eigen::Vector3d centre(0.01, -0.02, 0.03);
  // The COLLADA file in millimetres, Z up, its centre in the node's transform.
  testing::writeBoxFiles(scratch.path(), size, centre);
  for (const char* name : {"box.stl", "box.obj", "box.dae"}) {
    const auto [low, high] = bounds(readMeshVertices(scratch.path() / name));
    EXPECT_LT((low - (centre - size / 2)).norm(), 1e-6) << name << ": " << low.transpose();
    EXPECT_LT((high - (centre + size / 2)).norm(), 1e-6) << name << ": " << high.transpose();
  }
}

TEST(MeshVertices, RejectsAFileThatIsNoMesh) {
  const ScratchDirectory scratch("servowalk_mesh_test", "garbage");
  testing::writeTextFile(scratch.path() / "broken.dae", "<COLLADA>not a mesh");
  try {
    (void)readMeshVertices(scratch.path() / "broken.dae");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(testing::isOneLineNaming(e.what(), {"broken.dae"})) << e.what();
  }
}

TEST(UrdfLoader, LoadsMeshGeometryWithItsScale) {
  const ScratchDirectory scratch("servowalk_mesh_test", "urdf");
  fs::create_directories(scratch.path() / "pkg/meshes");
  testing::writeBoxStl(scratch.path() / "pkg/meshes/box.stl", Eigen::Vector3d::Ones());
  const Model model =
      parseUrdf(testing::meshLinkUrdf({"package://pkg/meshes/box.stl"}, " scale=\"2 3 4\""),
                (scratch.path() / "r.urdf").string(), {}, {{"pkg", scratch.path() / "pkg"}});
  ASSERT_EQ(model.geometries.size(), 1U);
  const Geometry& mesh = model.geometries[0];
  EXPECT_EQ(mesh.shape, Geometry::Shape::kMesh);
  EXPECT_EQ(mesh.mesh_file, scratch.path() / "pkg/meshes/box.stl");
  EXPECT_EQ(mesh.size, Eigen::Vector3d(2, 3, 4));
  EXPECT_DOUBLE_EQ(mesh.X_body_geom.p.z(), 0.5);
  EXPECT_FALSE(mesh.collision);
}

TEST(UrdfLoader, AMissingMeshNamesTheElementAndTheFile) {
  const ScratchDirectory scratch("servowalk_mesh_test", "missing");
  try {
    (void)parseUrdf(testing::meshLinkUrdf({"meshes/none.dae"}),
                    (scratch.path() / "r.urdf").string());
    FAIL() << "no error";
  } catch (const config::LoadError& e) {
    EXPECT_TRUE(testing::isOneLineNaming(e.what(), {"r.urdf", "base/visual/0", "meshes/none.dae"}))
        << e.what();
  }
}

TEST(RobotModule, ChecksTheSoleAgainstAMeshFoot) {
  const ScratchDirectory scratch("servowalk_mesh_test", "sole");
  testing::writeBoxStl(scratch.path() / "foot.stl", Eigen::Vector3d(0.224, 0.13, 0.03));
  // 2 cm higher: the sole frame 2 cm under the foot.
  testing::writeBoxStl(scratch.path() / "high.stl", Eigen::Vector3d(0.224, 0.13, 0.03),
                       Eigen::Vector3d(0, 0, 0.02));
  const RobotModule module =
      loadRobotModule(testing::writeHrp4likeWithMeshFeet(scratch.path(), "foot.stl"));
  const auto foot =
      std::find_if(module.model.geometries.begin(), module.model.geometries.end(),
                   [](const Geometry& g) { return g.shape == Geometry::Shape::kMesh; });
  ASSERT_NE(foot, module.model.geometries.end());
  EXPECT_TRUE(foot->collision);
  try {
    (void)loadRobotModule(testing::writeHrp4likeWithMeshFeet(scratch.path(), "high.stl"));
    FAIL() << "no error";
  } catch (const config::LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("20 mm below the bottom"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace servowalk::model
