// Prints, as JSON, what the replay viewer's kinematics (viewer/src/kinematics.js) is checked
// against: the scene description of a MuJoCo model with turned bodies, off-centre hinges, slide,
// ball, free and mocap bodies (app::replaySceneDescription), random configurations, and the
// bodies' poses MuJoCo's mj_kinematics computes for them.
#include <mujoco/mujoco.h>

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>

#include "servowalk/app/replay_scene.hpp"

namespace {

constexpr const char* kScene = R"(
<mujoco>
  <worldbody>
    <body name="base" pos="0.3 -0.2 1.0" quat="0.9 0.1 0.3 -0.2">
      <freejoint/>
      <geom type="box" size="0.1 0.1 0.1"/>
      <body name="arm" pos="0.1 0.05 -0.02" quat="0.7 0.7 0.1 0">
        <joint type="hinge" axis="0.2 1 0.3" pos="0.03 -0.02 0.05" ref="0.4"/>
        <geom type="capsule" size="0.02 0.1"/>
        <body name="slider" pos="0 0 -0.2" euler="0.3 -0.5 1.2">
          <joint type="slide" axis="1 0.5 0" ref="-0.1"/>
          <geom type="sphere" size="0.03"/>
          <body name="wrist" pos="0.05 0 0">
            <joint type="hinge" axis="0 0 1" pos="0.02 0 0"/>
            <joint type="ball" pos="0.01 0.02 -0.03"/>
            <geom type="cylinder" size="0.01 0.02"/>
            <site name="tip" pos="0.04 0.01 0.02"/>
          </body>
        </body>
      </body>
    </body>
    <body name="marker" mocap="true" pos="1 2 0.5" quat="0.5 0.5 0.5 0.5">
      <geom type="box" size="0.05 0.05 0.01"/>
    </body>
  </worldbody>
</mujoco>
)";

}  // namespace

int main() try {
  char error[1024] = "";
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  mj_makeEmptyFileVFS(&vfs, "scene.xml", static_cast<int>(std::char_traits<char>::length(kScene)));
  std::copy(kScene, kScene + std::char_traits<char>::length(kScene),
            static_cast<char*>(vfs.filedata[mj_findFileVFS(&vfs, "scene.xml")]));
  mjModel* model = mj_loadXML("scene.xml", &vfs, error, sizeof(error));
  mj_deleteVFS(&vfs);
  if (model == nullptr) {
    std::cerr << "kinematics_reference: " << error << "\n";
    return 1;
  }
  mjData* data = mj_makeData(model);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1.5, 1.5);
  nlohmann::json samples = nlohmann::json::array();
  for (int sample = 0; sample < 5; ++sample) {
    for (int i = 0; i < model->nq; ++i) {
      data->qpos[i] = uniform(random);
    }
    mj_normalizeQuat(model, data->qpos);
    mj_kinematics(model, data);
    nlohmann::json positions = nlohmann::json::array();
    nlohmann::json orientations = nlohmann::json::array();
    for (std::ptrdiff_t b = 1; b < model->nbody; ++b) {
      positions.push_back(std::vector<double>(data->xpos + 3 * b, data->xpos + 3 * b + 3));
      orientations.push_back(std::vector<double>(data->xquat + 4 * b, data->xquat + 4 * b + 4));
    }
    samples.push_back({{"qpos", std::vector<double>(data->qpos, data->qpos + model->nq)},
                       {"positions", positions},
                       {"orientations", orientations}});
  }
  std::cout << nlohmann::json{{"scene", servowalk::app::replaySceneDescription(*model)},
                              {"samples", samples}}
                   .dump()
            << "\n";
  mj_deleteData(data);
  mj_deleteModel(model);
  return 0;
} catch (const std::exception& error) {
  std::cerr << "kinematics_reference: " << error.what() << "\n";
  return 1;
}
