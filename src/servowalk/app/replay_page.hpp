#pragma once

#include <filesystem>
#include <string_view>

namespace servowalk::app {

// What `servowalk view` wrote.
struct ReplayPage {
  std::filesystem::path path;  // OUT_DIR/replay.html
  std::size_t ticks = 0;       // the log's rows, each a pose of the robot
  std::size_t footsteps = 0;
  std::size_t camera_frames = 0;  // head camera images embedded (perception.image.save_every)
};

// `servowalk view OUT_DIR`: writes OUT_DIR/replay.html, one self-contained page (the viewer's
// script bundled in the binary, the run's data inline) that replays the run of OUT_DIR — its
// summary.json, log.csv and scene.xml, and the head camera's frames/ if any (docs/viewer.md).
// A missing or bad input is a config::LoadError naming the file (and the key or column).
ReplayPage writeReplayPage(const std::filesystem::path& out_dir);

// The viewer's script (viewer/, bundled with three.js when the binary was built).
[[nodiscard]] std::string_view replayScript();

}  // namespace servowalk::app
