#include "servowalk/app/scenario_runner.hpp"

#include <chrono>
#include <filesystem>
#include <sstream>

#include "servowalk/app/control_loop.hpp"
#include "servowalk/app/run_recorder.hpp"
#include "servowalk/app/visual_world.hpp"
#include "servowalk/config/load_error.hpp"
#include "servowalk/model/crba.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/perception/tagged_target.hpp"
#include "servowalk/sim/position_servo.hpp"

namespace servowalk::app {

namespace {

// The scene's physics options, with the scenario's tagged target when it has one and the
// external camera when the run records pictures.
sim::SceneOptions sceneOptions(const Scenario& scenario) {
  sim::SceneOptions options = scenario.physics;
  if (!scenario.outputs.dir.empty()) {
    options.mesh_cache_dir = std::filesystem::path(scenario.outputs.dir) / "meshes";
  }
  if (scenario.visual) {
    perception::addTaggedTarget(VisualWorld::targetSpec(scenario.visual->target), options);
  }
  if (scenario.recordsPictures()) {
    addVideoCamera(scenario, options);
  }
  return options;
}

model::RobotModule loadModule(const Scenario& scenario) {
  model::RobotModule module = model::loadRobotModule(scenario.robot_module);
  if (scenario.friction) {
    module.friction = *scenario.friction;
  }
  return module;
}

}  // namespace

ScenarioRunner::ScenarioRunner(const Scenario& scenario)
    : scenario_(scenario),
      module_(loadModule(scenario)),
      simulated_module_(withModelError(module_, scenario.model_error)),
      scene_mjcf_(sim::writeSceneMjcf(simulated_module_, sceneOptions(scenario))),
      simulation_(scene_mjcf_, "MuJoCo scene generated from " + module_.file) {
  applyModuleTaskGains(module_, scenario_);
  if (scenario.controller.whole_body.mode == wbc::ControlMode::kPosition) {
    checkPdStability();
  }
  loop_ = std::make_unique<ControlLoop>(scenario_, module_, simulated_module_.model, simulation_);
}

ScenarioRunner::~ScenarioRunner() = default;

const std::vector<std::string>& ScenarioRunner::logColumns() const {
  return loop_->logColumns();
}

void ScenarioRunner::checkPdStability() const {
  const model::Model& model = simulated_module_.model;
  model::Data data(model);
  model::forwardKinematics(model, data, module_.half_sitting, Eigen::VectorXd::Zero(model.nv));
  model::crba(model, data);
  const Eigen::VectorXd joint_inertia = data.M.diagonal().tail(model.njoints());
  const sim::PositionServo servo(module_);
  const double h = scenario_.physics.timestep;
  if (const std::optional<int> joint = servo.firstUnstableJoint(joint_inertia, h)) {
    std::ostringstream what;
    what << "explicit PD is unstable at physics.timestep " << h << " s: joint inertia "
         << joint_inertia[*joint] << " kg m^2 must exceed h*kd/2 + h^2*kp/4 = "
         << h * servo.kd()[*joint] / 2.0 + h * h * servo.kp()[*joint] / 4.0
         << " (raise the armature, lower the gains or the timestep)";
    throw config::LoadError(module_.file, "joints." + model.jointName(*joint), what.str());
  }
}

RunSummary ScenarioRunner::run(RunLog* log, const Progress& progress) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  int done = 0;
  bool going = true;
  while (going && done < loop_->ticks()) {
    going = loop_->tick(done, log);
    if (progress) {
      progress(done * scenario_.control_period);
    }
    ++done;
  }
  loop_->finish();
  RunSummary summary =
      loop_->summarize(done, std::chrono::duration<double>(Clock::now() - start).count());
  if (const ModelError& error = scenario_.model_error; error.any()) {
    summary.model_error = ModelErrorResult{
        error.mass_scale, error.mass_noise,          error.seed,
        error.com_offset, module_.model.totalMass(), simulated_module_.model.totalMass()};
  }
  return summary;
}

}  // namespace servowalk::app
