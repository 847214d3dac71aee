// Rendering at a size changed after construction.
#include "servowalk/perception/offscreen_renderer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "perception_scene.hpp"

namespace servowalk::perception {
namespace {

// Largest difference between two images' bytes, and how many bytes differ.
std::pair<int, std::size_t> difference(const std::vector<std::uint8_t>& a,
                                       const std::vector<std::uint8_t>& b) {
  int largest = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const int d = std::abs(int{a[i]} - int{b[i]});
    largest = std::max(largest, d);
    count += d > 0 ? 1 : 0;
  }
  return {largest, count};
}

TEST(OffscreenRendererTest, ResizedRendersLikeARendererOfThatSize) {
  testing::PerceptionScene scene;
  OffscreenRenderer resized(scene.simulation(), 640, 480);
  resized.render(scene.simulation(), scene.cameraId());
  resized.resize(scene.simulation(), 320, 240);
  OffscreenRenderer small(scene.simulation(), 320, 240);
  resized.render(scene.simulation(), scene.cameraId());
  small.render(scene.simulation(), scene.cameraId());
  ASSERT_EQ(resized.rgb().size(), small.rgb().size());
  EXPECT_EQ(resized.width(), 320);
  EXPECT_EQ(resized.gray().width, 320);
  const auto [largest, count] = difference(resized.rgb(), small.rgb());
  EXPECT_EQ(largest, 0) << count << " bytes differ";
  EXPECT_THROW(resized.resize(scene.simulation(), 641, 480), std::runtime_error);
}

}  // namespace
}  // namespace servowalk::perception
