#include "servowalk/app/replay_page.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "servowalk/app/log_table.hpp"
#include "servowalk/app/replay_footsteps.hpp"
#include "servowalk/app/replay_scene.hpp"
#include "servowalk/config/load_error.hpp"
#include "servowalk/config/text_file.hpp"
#include "servowalk/model/yaw.hpp"
#include "servowalk/sim/mjcf_writer.hpp"
#include "servowalk/sim/simulation.hpp"

// The bundle's bytes, linked in by replay_script.S.
extern "C" const char servowalk_replay_script_begin[];
extern "C" const char servowalk_replay_script_end[];

namespace servowalk::app {

namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;

// Values rounded to a micrometre or microradian: the page's size, well under the viewer's
// millimetre.
double rounded(double value) {
  return std::isfinite(value) ? std::round(value * 1e6) / 1e6 : 0.0;
}

Json roundedArray(const std::vector<double>& values) {
  Json out = Json::array();
  for (double value : values) {
    out.push_back(std::isfinite(value) ? Json(rounded(value)) : Json(nullptr));
  }
  return out;
}

// The log's configuration columns (q_*, in their order) as the simulation's state.
std::vector<const std::vector<double>*> configurationColumns(const LogTable& log, int nq) {
  std::vector<const std::vector<double>*> out;
  for (const std::string& name : log.names) {
    if (name.starts_with("q_")) {
      out.push_back(&log.column(name));
    }
  }
  if (static_cast<int>(out.size()) != nq) {
    throw config::LoadError(log.path.string(), "q_*",
                            std::to_string(out.size()) +
                                " configuration columns, the scene's robot has " +
                                std::to_string(nq));
  }
  return out;
}

int siteId(const mjModel& m, const char* name, const fs::path& scene) {
  const int id = mj_name2id(&m, mjOBJ_SITE, name);
  if (id < 0) {
    throw config::LoadError(scene.string(), name, "no such site (a scene older than this viewer?)");
  }
  return id;
}

// The robot's MuJoCo configuration at every tick (flat, rows × nq) and its soles' x, y, yaw.
struct Trajectory {
  std::vector<double> qpos;
  std::array<std::vector<Eigen::Vector3d>, 2> soles;
};

Trajectory replayTrajectory(const LogTable& log, sim::Simulation& simulation,
                            const fs::path& scene) {
  const auto columns = configurationColumns(log, simulation.nq());
  const mjModel& m = *simulation.mujocoModel();
  const mjData& d = *simulation.mujocoData();
  const std::array<int, 2> soles{siteId(m, sim::kSoleSiteNames[0], scene),
                                 siteId(m, sim::kSoleSiteNames[1], scene)};
  Eigen::VectorXd q(simulation.nq());
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(simulation.nv());
  Trajectory out;
  out.qpos.reserve(log.rows() * static_cast<std::size_t>(m.nq));
  for (std::size_t row = 0; row < log.rows(); ++row) {
    for (int i = 0; i < q.size(); ++i) {
      q[i] = (*columns[i])[row];
    }
    if (!q.allFinite()) {
      throw config::LoadError(log.path.string(), "line " + std::to_string(row + 2),
                              "a configuration value is not a number");
    }
    simulation.setState(q, v);
    out.qpos.insert(out.qpos.end(), d.qpos, d.qpos + m.nq);
    for (int side = 0; side < 2; ++side) {
      const auto site = static_cast<std::ptrdiff_t>(soles[side]);
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d.site_xmat +
                                                                             9 * site);
      const double* p = d.site_xpos + 3 * site;
      out.soles[side].emplace_back(p[0], p[1], model::yawOf(R));
    }
  }
  return out;
}

Json footstepsJson(const std::vector<Footstep>& footsteps) {
  Json out = Json::array();
  for (const Footstep& step : footsteps) {
    out.push_back(
        {{"side", step.side == 0 ? "left" : "right"},
         {"start", step.start_s},
         {"end", step.end_s},
         {"planned",
          {rounded(step.planned.x()), rounded(step.planned.y()), rounded(step.planned.z())}},
         {"actual",
          {rounded(step.actual.x()), rounded(step.actual.y()), rounded(step.actual.z())}}});
  }
  return out;
}

// The columns the viewer draws, when the log has them (a run without a walk has no QP ZMP, a
// run without a target no target columns).
Json traces(const LogTable& log) {
  Json out = Json::object();
  for (const char* name :
       {"com_x", "com_y", "com_z", "zmp_x", "zmp_y", "left_fz", "right_fz", "qp_zmp_x", "qp_zmp_y",
        "target_true_x", "target_true_y", "target_true_z", "gaze_error_px"}) {
    if (log.has(name)) {
      out[name] = roundedArray(log.column(name));
    }
  }
  return out;
}

// The head camera's saved frames (perception.csv's capture index and stamp, frames/
// frame_<index>.png), in capture order.
Json cameraFrames(const fs::path& out_dir) {
  Json out = Json::array();
  const fs::path captures = out_dir / "perception.csv";
  if (!fs::exists(out_dir / "frames") || !fs::exists(captures)) {
    return out;
  }
  const LogTable table = readLogTable(captures);
  const std::vector<double>& index = table.column("index");
  const std::vector<double>& stamp = table.column("stamp_s");
  for (std::size_t row = 0; row < table.rows(); ++row) {
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%06lld.png", static_cast<long long>(index[row]));
    const fs::path png = out_dir / "frames" / name;
    if (fs::exists(png)) {
      const std::string bytes = config::readTextFile(png.string());
      out.push_back(
          {{"time", stamp[row]},
           {"png", base64(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size())}});
    }
  }
  return out;
}

Json readSummary(const fs::path& path) {
  try {
    return Json::parse(config::readTextFile(path.string()));
  } catch (const Json::parse_error& error) {
    throw config::LoadError(path.string(), "", std::string("not valid JSON: ") + error.what());
  }
}

// The page: the data as JSON in a non-executed script element ("</" escaped so that no string
// in it ends the element), then the viewer's script.
std::string pageText(const Json& data, const std::string& title) {
  std::string json = data.dump();
  for (std::size_t at = json.find("</"); at != std::string::npos; at = json.find("</", at + 3)) {
    json.replace(at, 2, "<\\/");
  }
  std::string escaped_title;
  for (char c : title) {
    escaped_title += c == '<'   ? std::string("&lt;")
                     : c == '&' ? std::string("&amp;")
                                : std::string(1, c);
  }
  std::string page =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>";
  page += escaped_title;
  page +=
      "</title>\n</head>\n<body>\n<script id=\"servowalk-replay-data\" type=\"application/json\">";
  page += json;
  page += "</script>\n<script>\n";
  page += replayScript();
  page += "\n</script>\n</body>\n</html>\n";
  return page;
}

}  // namespace

std::string_view replayScript() {
  return {servowalk_replay_script_begin,
          static_cast<std::size_t>(servowalk_replay_script_end - servowalk_replay_script_begin)};
}

ReplayPage writeReplayPage(const fs::path& out_dir) {
  const Json summary = readSummary(out_dir / "summary.json");
  const LogTable log = readLogTable(out_dir / "log.csv");
  const fs::path scene_path = out_dir / "scene.xml";
  sim::Simulation simulation(config::readTextFile(scene_path.string()), scene_path.string());
  const Trajectory trajectory = replayTrajectory(log, simulation, scene_path);
  const std::vector<Footstep> footsteps = findFootsteps(log, trajectory.soles);
  const mjModel& m = *simulation.mujocoModel();
  Json data = {{"summary", summary},
               {"scene", replaySceneDescription(m)},
               {"time", roundedArray(log.column("time"))},
               {"qpos", roundedArray(trajectory.qpos)},
               {"traces", traces(log)},
               {"footsteps", footstepsJson(footsteps)},
               {"frames", cameraFrames(out_dir)}};
  const int target = mj_name2id(&m, mjOBJ_BODY, "target");
  data["target_body"] = target > 0 ? Json(target - 1) : Json(nullptr);
  const std::string title = "servowalk replay: " + summary.value("scenario", out_dir.string());
  ReplayPage page;
  page.path = out_dir / "replay.html";
  page.ticks = log.rows();
  page.footsteps = footsteps.size();
  page.camera_frames = data["frames"].size();
  const fs::path temporary = out_dir / "replay.html.tmp";
  {
    std::ofstream out(temporary, std::ios::binary);
    out << pageText(data, title);
    if (!out) {
      throw config::LoadError(temporary.string(), "", "cannot write the file");
    }
  }
  fs::rename(temporary, page.path);
  return page;
}

}  // namespace servowalk::app
