#include "servowalk/app/run_recorder.hpp"

#include <mujoco/mujoco.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "servowalk/perception/png_writer.hpp"

namespace servowalk::app {

namespace {

// The default external camera position (m, world): on the robot's right of the segment from
// the start (the origin) to the target, 2 m from its point 45 % of the way, 1.5 m high: the
// end of the run, where the hand meets the target, is seen over the robot's right shoulder,
// with the tagged face (which looks back along the path) in view.
Eigen::Vector3d defaultCameraPosition(const Scenario& scenario) {
  const Eigen::Vector2d goal =
      scenario.visual ? Eigen::Vector2d(scenario.visual->target.X_world_target.p.head<2>())
                      : Eigen::Vector2d(1.0, 0.0);
  const Eigen::Vector2d along_path = 0.45 * goal;
  const Eigen::Vector2d along =
      goal.norm() > 1e-6 ? Eigen::Vector2d(goal.normalized()) : Eigen::Vector2d::UnitX();
  const Eigen::Vector2d right(along.y(), -along.x());
  const Eigen::Vector2d p = along_path + 2.0 * right;
  return {p.x(), p.y(), 1.5};
}

}  // namespace

void addVideoCamera(const Scenario& scenario, const model::RobotModule& module,
                    sim::SceneOptions& scene) {
  const Outputs& outputs = scenario.outputs;
  const Eigen::Vector3d p = outputs.video_camera.value_or(defaultCameraPosition(scenario));
  std::ostringstream camera;
  camera.precision(9);
  camera << "    <camera name=\"" << kVideoCameraName << "\" mode=\"targetbody\" target=\""
         << module.model.body_names[0] << "\" pos=\"" << p.x() << " " << p.y() << " " << p.z()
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
