#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "servowalk/app/scenario.hpp"
#include "servowalk/model/robot_module.hpp"
#include "servowalk/perception/offscreen_renderer.hpp"
#include "servowalk/sim/mjcf_writer.hpp"
#include "servowalk/sim/simulation.hpp"

namespace servowalk::app {

// The MuJoCo name of the external (video) camera a recorded scene gets.
inline constexpr const char* kVideoCameraName = "video_camera";

// Adds the external camera of `outputs.video`/`outputs.screenshots` to a scene: fixed in the
// world, aimed at the middle of the path from the robot's start to the target (1 m ahead without
// a target) 0.75 m high (MuJoCo's "targetbody" mode on a static body there), at the scenario's
// video_camera position or, by default, to the right of the path, far enough that the start
// and the target both fit the view, 1.4 m high. Enlarges the scene's offscreen buffer to the
// video size.
void addVideoCamera(const Scenario& scenario, sim::SceneOptions& scene);

// Pictures of a run a person can look at (docs/scenario.md, outputs): an MP4 video from the
// external camera (frames rendered headless and piped into Debian's ffmpeg, H.264), and at the
// end screenshots from the external and the head camera (PNG). Renders on the CPU (OSMesa).
// One renderer (one GL context: llvmpipe compiles its pipeline for each, which takes a
// noticeable fraction of a second) renders the video and both screenshots. Built before the
// run rather than on a second thread, where the compiling would compete with the simulation
// for the cores.
class RunRecorder {
 public:
  // Starts ffmpeg when a video is asked for; throws std::runtime_error naming what failed.
  RunRecorder(const Scenario& scenario, const model::RobotModule& module,
              const sim::Simulation& simulation);
  ~RunRecorder();
  RunRecorder(const RunRecorder&) = delete;
  RunRecorder& operator=(const RunRecorder&) = delete;

  // Call after the physics steps that reach time t (s): renders a video frame when one is due.
  void step(double t, sim::Simulation& simulation);
  // Writes the screenshots and closes the video; false (with `error` set) when ffmpeg failed.
  bool finish(sim::Simulation& simulation, std::string& error);

 private:
  struct PipeCloser {
    void operator()(std::FILE* pipe) const;
  };
  static void screenshot(sim::Simulation& simulation, perception::OffscreenRenderer& renderer,
                         int camera_id, const std::string& path);

  Outputs outputs_;
  int video_camera_ = -1;
  Eigen::Vector2i head_size_;  // px, the head camera's image
  perception::OffscreenRenderer renderer_;
  std::unique_ptr<std::FILE, PipeCloser> ffmpeg_;
  std::int64_t frames_ = 0;
};

}  // namespace servowalk::app
