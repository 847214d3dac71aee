#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "servowalk/perception/tag_image.hpp"
#include "servowalk/sim/simulation.hpp"
#include "servowalk/vision/pinhole_camera.hpp"

namespace servowalk::perception {

// Headless rendering of one MuJoCo camera on the CPU (Mesa's OSMesa, llvmpipe): a
// compatibility-profile OSMesa context, then mjr_makeContext; MuJoCo's offscreen buffer (the
// scene's <visual><global offwidth/offheight>, at least width x height) holds the frame, rendered
// into its bottom-left width x height viewport without shadows, reflections or skybox. Each
// renderer owns its GL context and makes it current to draw, so several may coexist in one thread,
// or be drawn on different threads. Not thread-safe.
class OffscreenRenderer {
 public:
  // Throws std::runtime_error when OSMesa cannot create the context or the scene's offscreen
  // buffer is smaller than width x height.
  OffscreenRenderer(const sim::Simulation& simulation, int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Draws the scene's skybox (a horizon for pictures) or not, the default (perception's frames
  // keep the cost of a frame down).
  void setSky(bool on);

  // Renders later frames at width x height, which must fit the offscreen buffer like the
  // constructor's size (std::runtime_error otherwise). Allocates.
  void resize(const sim::Simulation& simulation, int width, int height);

  // Renders MuJoCo camera `camera_id` as the simulator's current data shows it (the poses of
  // the last mj_step or mj_forward), into rgb() and gray(), rows top-down: updateScene, then
  // draw.
  void render(sim::Simulation& simulation, int camera_id);
  // The two halves of render(): the scene's geometry from the simulator (CPU, no GL), and the
  // GL drawing and read-back of that scene. draw() may run on another thread than
  // updateScene() (the context is made current on the calling thread), never concurrently
  // with this renderer's other calls.
  void updateScene(sim::Simulation& simulation, int camera_id);
  void draw();

  [[nodiscard]] int width() const { return width_; }    // px
  [[nodiscard]] int height() const { return height_; }  // px
  // RGB bytes of the last frame, width * height * 3, rows top-down.
  [[nodiscard]] const std::vector<std::uint8_t>& rgb() const { return rgb_; }
  // Its luminance (Rec. 601 weights).
  [[nodiscard]] const GrayImage& gray() const { return gray_; }

  // The pinhole model of this renderer's image of MuJoCo camera `camera_id`: MuJoCo keeps the
  // camera's vertical field of view (cam_fovy) and square pixels for any viewport, so
  // fy = fx = (height / 2) / tan(fovy / 2) and the principal point is the image centre,
  // ((width - 1) / 2, (height - 1) / 2) with pixel centres at integers.
  [[nodiscard]] vision::PinholeCamera intrinsics(const sim::Simulation& simulation,
                                                 int camera_id) const;

 private:
  void allocateImages();

  struct Gl;  // OSMesa and MuJoCo rendering state
  std::unique_ptr<Gl> gl_;
  int width_;
  int height_;
  std::vector<std::uint8_t> bottom_up_;  // mjr_readPixels output, rows bottom-up
  std::vector<std::uint8_t> rgb_;
  GrayImage gray_;
};

}  // namespace servowalk::perception
