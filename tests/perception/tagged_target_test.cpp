#include "servowalk/perception/tagged_target.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "perception_scene.hpp"
#include "servowalk/config/load_error.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/perception/tag_image.hpp"

namespace servowalk::perception {
namespace {

TEST(TaggedTargetTest, TagImageHasTheFamilyBorderAndTheWhiteMargin) {
  const GrayImage image = makeTag36h11Image(7, 4, 8);
  ASSERT_EQ(image.width, 8 * 4 + 16);
  ASSERT_EQ(image.height, image.width);
  const auto at = [&](int u, int v) { return image.pixels[v * image.width + u]; };
  EXPECT_EQ(at(0, 0), 255);  // white margin
  EXPECT_EQ(at(7, 20), 255);
  EXPECT_EQ(at(8, 8), 0);            // black ring, top-left cell
  EXPECT_EQ(at(8 + 31, 8 + 31), 0);  // bottom-right cell
  EXPECT_EQ(at(8 + 16, 8 + 1), 0);   // top ring
  EXPECT_THROW(makeTag36h11Image(tag36h11CodeCount(), 4, 8), std::invalid_argument);
}

TEST(TaggedTargetTest, MjcfReferencesTheWrittenTexture) {
  TaggedTargetSpec spec;
  spec.tag_id = 12;
  spec.texture_dir = ::testing::TempDir() + "/servowalk_tag_test";
  const TaggedTargetMjcf mjcf = writeTaggedTargetMjcf(spec);
  EXPECT_TRUE(std::filesystem::exists(mjcf.texture_path));
  EXPECT_NE(mjcf.assets.find(mjcf.texture_path), std::string::npos);
  EXPECT_NE(mjcf.worldbody.find("mocap=\"true\""), std::string::npos);
}

TEST(TaggedTargetTest, BadSpecsNameTheirField) {
  TaggedTargetSpec spec;
  spec.tag_id = 587;
  try {
    (void)writeTaggedTargetMjcf(spec);
    FAIL() << "tag_id 587 accepted";
  } catch (const config::LoadError& error) {
    EXPECT_EQ(error.where(), "tag_id");
  }
  spec = {};
  spec.border_m = 0.001;  // less than one cell (0.02 m)
  EXPECT_THROW((void)writeTaggedTargetMjcf(spec), config::LoadError);
}

TEST(TaggedTargetTest, TargetPoseFollowsItsMocapPose) {
  testing::PerceptionScene scene;
  model::SE3 X_world_target;
  X_world_target.R =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X_world_target.p = Eigen::Vector3d(1.2, -0.3, 0.9);
  scene.target().setPose(scene.simulation(), X_world_target);
  mj_forward(scene.simulation().mujocoModel(), scene.simulation().mujocoData());
  const model::SE3 X = scene.target().pose(scene.simulation());
  EXPECT_LT((X.p - X_world_target.p).norm(), 1e-12);
  EXPECT_LT((X.R - X_world_target.R).norm(), 1e-9);
  EXPECT_THROW(TargetBody(scene.simulation(), "no_such_target"), config::LoadError);
}

// The target stands on a post from its backing down to the floor, with a disc on the floor, both
// drawn only; turned and tilted, the post still ends on the floor below the backing's centre.
TEST(TaggedTargetTest, StandsOnAPostDownToTheFloorThatTouchesNothing) {
  TaggedTargetSpec spec;
  spec.X_world_target.R =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 1.0, 0.3).normalized()).toRotationMatrix();
  spec.X_world_target.p = Eigen::Vector3d(1.5, -0.4, 0.9);
  testing::PerceptionScene scene(spec);
  const mjModel* m = scene.simulation().mujocoModel();
  const mjData* d = scene.simulation().mujocoData();
  const int post = mj_name2id(m, mjOBJ_GEOM, "target_post");
  const int base = mj_name2id(m, mjOBJ_GEOM, "target_post_base");
  ASSERT_GE(post, 0);
  ASSERT_GE(base, 0);
  for (const int geom : {post, base}) {
    EXPECT_EQ(m->geom_contype[geom], 0);
    EXPECT_EQ(m->geom_conaffinity[geom], 0);
  }
  // A cylinder's axis is its frame's z; its ends are ± its half-length along it.
  const auto end = [&](int geom, double sign) {
    const Eigen::Vector3d centre(d->geom_xpos + 3 * geom);
    const Eigen::Vector3d axis(d->geom_xmat[9 * geom + 2], d->geom_xmat[9 * geom + 5],
                               d->geom_xmat[9 * geom + 8]);
    return Eigen::Vector3d(centre + sign * m->geom_size[3 * geom + 1] * axis);
  };
  const Eigen::Vector3d lower =
      end(post, 1.0).z() < end(post, -1.0).z() ? end(post, 1.0) : end(post, -1.0);
  const Eigen::Vector3d upper =
      end(post, 1.0).z() < end(post, -1.0).z() ? end(post, -1.0) : end(post, 1.0);
  EXPECT_NEAR(lower.z(), 0.0, 1e-9);
  EXPECT_NEAR((upper - lower).head<2>().norm(), 0.0, 1e-9);  // vertical
  const Eigen::Vector3d backing_centre =
      spec.X_world_target.actPoint(Eigen::Vector3d(0.0, 0.0, -0.001 - 0.5 * spec.backing_depth_m));
  EXPECT_LT((upper - backing_centre).norm(), 1e-9);
  EXPECT_NEAR(std::min(end(base, 1.0).z(), end(base, -1.0).z()), 0.0, 1e-9);
}

// MuJoCo's camera, converted to the optical convention, is our model's camera frame: the
// ground truth and the controller's kinematics agree about where the camera is.
TEST(TaggedTargetTest, MujocoHeadCameraIsOurOpticalFrame) {
  testing::PerceptionScene scene;
  const model::Model& model = scene.module().model;
  model::Data data(model);
  model::forwardKinematics(model, data, scene.q(), Eigen::VectorXd::Zero(model.nv));
  const model::SE3 ours = model::framePlacement(model, data, scene.module().camera.frame);
  const model::SE3 mujoco = scene.X_world_camera();
  EXPECT_LT((ours.p - mujoco.p).norm(), 1e-9);
  EXPECT_LT((ours.R - mujoco.R).norm(), 1e-9);
}

}  // namespace
}  // namespace servowalk::perception
