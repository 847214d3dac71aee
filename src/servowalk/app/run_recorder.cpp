#include "servowalk/app/run_recorder.hpp"

#include <mujoco/mujoco.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "servowalk/perception/png_writer.hpp"

namespace servowalk::app {

namespace {

// Where the external camera looks (m, world): the middle of the path from the start (the
// origin) to the target, at 0.75 m.
Eigen::Vector3d cameraAim(const Eigen::Vector2d& goal) {
  return {0.5 * goal.x(), 0.5 * goal.y(), 0.75};
}

// The default external camera position (m, world): on the robot's right of the path, far enough
// that the start and the target both fit the 50° × 64° view with 0.6 m to spare, at least 2.5 m
// away, 1.4 m high: the robot and the target are in the picture from the start to the end,
// the tagged face (which looks back along the path) in view.
Eigen::Vector3d defaultCameraPosition(const Eigen::Vector2d& goal) {
  const Eigen::Vector2d along =
      goal.norm() > 1e-6 ? Eigen::Vector2d(goal.normalized()) : Eigen::Vector2d::UnitX();
  const Eigen::Vector2d right(along.y(), -along.x());
  const double half_width_rad = 32.0 * std::numbers::pi / 180.0;
  const double distance = std::max(2.5, (0.5 * goal.norm() + 0.6) / std::tan(half_width_rad));
  const Eigen::Vector2d p = 0.5 * goal + distance * right;
  return {p.x(), p.y(), 1.4};
}

}  // namespace

void addVideoCamera(const Scenario& scenario, sim::SceneOptions& scene) {
  const Outputs& outputs = scenario.outputs;
  const Eigen::Vector2d goal =
      scenario.visual ? Eigen::Vector2d(scenario.visual->target.X_world_target.p.head<2>())
                      : Eigen::Vector2d(1.0, 0.0);
  const Eigen::Vector3d p = outputs.video_camera.value_or(defaultCameraPosition(goal));
  const Eigen::Vector3d aim = cameraAim(goal);
  std::ostringstream camera;
  camera.precision(9);
  // A static body without geometry for the camera to aim at.
  camera << "    <body name=\"" << kVideoCameraName << "_aim\" pos=\"" << aim.x() << " " << aim.y()
         << " " << aim.z() << "\"/>\n"
         << "    <camera name=\"" << kVideoCameraName << "\" mode=\"targetbody\" target=\""
         << kVideoCameraName << "_aim\" pos=\"" << p.x() << " " << p.y() << " " << p.z()
         << "\" fovy=\"50\"/>\n";
  scene.extra_worldbody += camera.str();
  scene.offscreen_width = std::max(scene.offscreen_width, outputs.video_width);
  scene.offscreen_height = std::max(scene.offscreen_height, outputs.video_height);
}

void RunRecorder::PipeCloser::operator()(std::FILE* pipe) const {
  pclose(pipe);
}

RunRecorder::RunRecorder(const Scenario& scenario, const model::RobotModule& module,
                         const sim::Simulation& simulation)
    : outputs_(scenario.outputs),
      video_camera_(mj_name2id(simulation.mujocoModel(), mjOBJ_CAMERA, kVideoCameraName)),
      head_size_(module.camera.width, module.camera.height),
      renderer_(simulation, outputs_.video_width, outputs_.video_height) {
  renderer_.setSky(true);
  if (video_camera_ < 0) {
    throw std::runtime_error("the scene has no camera '" + std::string(kVideoCameraName) + "'");
  }
  if (!outputs_.video) {
    return;
  }
  std::ostringstream command;
  command << "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " << outputs_.video_width
          << "x" << outputs_.video_height << " -r " << outputs_.video_fps
          << " -i - -c:v libx264 -preset veryfast -crf 23 -pix_fmt yuv420p '" << outputs_.dir
          << "/video.mp4'";
  ffmpeg_.reset(popen(command.str().c_str(), "w"));
  if (!ffmpeg_) {
    throw std::runtime_error("outputs.video: cannot start ffmpeg");
  }
}

RunRecorder::~RunRecorder() = default;

void RunRecorder::step(double t, sim::Simulation& simulation) {
  if (!ffmpeg_ || t + 1e-9 < static_cast<double>(frames_) / outputs_.video_fps) {
    return;
  }
  renderer_.render(simulation, video_camera_);
  std::fwrite(renderer_.rgb().data(), 1, renderer_.rgb().size(), ffmpeg_.get());
  ++frames_;
}

void RunRecorder::screenshot(sim::Simulation& simulation, perception::OffscreenRenderer& renderer,
                             int camera_id, const std::string& path) {
  renderer.render(simulation, camera_id);
  std::string error;
  if (!perception::writePng(path, renderer.rgb().data(), renderer.width(), renderer.height(),
                            perception::PngChannels::kRgb, &error)) {
    throw std::runtime_error(error);
  }
}

bool RunRecorder::finish(sim::Simulation& simulation, std::string& error) {
  if (outputs_.screenshots) {
    screenshot(simulation, renderer_, video_camera_, outputs_.dir + "/screenshot_external.png");
    const int head = mj_name2id(simulation.mujocoModel(), mjOBJ_CAMERA, sim::kHeadCameraName);
    if (head >= 0) {
      renderer_.resize(simulation, head_size_.x(), head_size_.y());
      screenshot(simulation, renderer_, head, outputs_.dir + "/screenshot_head.png");
    }
  }
  if (!ffmpeg_) {
    return true;
  }
  const int status = pclose(ffmpeg_.release());
  if (status != 0 || frames_ == 0) {
    error = "outputs.video: ffmpeg failed (status " + std::to_string(status) + ") after " +
            std::to_string(frames_) + " frames";
    return false;
  }
  return true;
}

}  // namespace servowalk::app
