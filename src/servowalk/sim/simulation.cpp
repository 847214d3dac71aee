#include "servowalk/sim/simulation.hpp"

#include <mujoco/mujoco.h>

#include <cstring>

#include "servowalk/config/load_error.hpp"
#include "servowalk/sim/state_bridge.hpp"

namespace servowalk::sim {

namespace {

// MuJoCo's default warning handler prints and appends to MUJOCO_LOG.TXT in the working
// directory; warnings are read back from mjData::warning instead (see step()).
void ignoreWarning(const char* /*message*/) {}

// Compiles MJCF text through MuJoCo's virtual file system, so no temporary file is written.
mjModel* compile(const std::string& mjcf, const std::string& scene_name) {
  constexpr const char* kVirtualName = "scene.xml";
  auto vfs = std::make_unique<mjVFS>();  // ≈ 2 MB, too large for the stack
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kVirtualName, static_cast<int>(mjcf.size())) != 0) {
    throw config::LoadError(scene_name, "", "cannot create MuJoCo's virtual scene file");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), kVirtualName)], mjcf.data(), mjcf.size());
  char error[1024] = "";
  mjModel* model = mj_loadXML(kVirtualName, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (model == nullptr) {
    throw config::LoadError(scene_name, "", std::string("MuJoCo rejected the scene: ") + error);
  }
  return model;
}

}  // namespace

void Simulation::ModelDeleter::operator()(mjModel_* model) const {
  mj_deleteModel(model);
}
void Simulation::DataDeleter::operator()(mjData_* data) const {
  mj_deleteData(data);
}

Simulation::Simulation(const std::string& mjcf, const std::string& scene_name) {
  mju_user_warning = ignoreWarning;
  model_.reset(compile(mjcf, scene_name));
  if (model_->njnt == 0 || model_->jnt_type[0] != mjJNT_FREE) {
    throw config::LoadError(scene_name, "", "the first joint of the scene must be a free joint");
  }
  data_.reset(mj_makeData(model_.get()));
  qpos_.resize(model_->nq);
  qvel_.resize(model_->nv);
}

Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

int Simulation::nq() const {
  return model_->nq;
}
int Simulation::nv() const {
  return model_->nv;
}
int Simulation::nu() const {
  return model_->nu;
}
double Simulation::timestep() const {
  return model_->opt.timestep;
}
double Simulation::time() const {
  return data_->time;
}

void Simulation::setState(const Eigen::Ref<const Eigen::VectorXd>& q,
                          const Eigen::Ref<const Eigen::VectorXd>& v) {
  mj_resetData(model_.get(), data_.get());
  toMujocoState(q, v, qpos_, qvel_);
  Eigen::Map<Eigen::VectorXd>(data_->qpos, model_->nq) = qpos_;
  Eigen::Map<Eigen::VectorXd>(data_->qvel, model_->nv) = qvel_;
  mj_forward(model_.get(), data_.get());
  derived_time_ = data_->time;
}

void Simulation::state(Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v) const {
  fromMujocoState(Eigen::Map<const Eigen::VectorXd>(data_->qpos, model_->nq),
                  Eigen::Map<const Eigen::VectorXd>(data_->qvel, model_->nv), q, v);
}

StepStatus Simulation::step(const Eigen::Ref<const Eigen::VectorXd>& ctrl, bool sensors) {
  Eigen::Map<Eigen::VectorXd>(data_->ctrl, model_->nu) = ctrl;
  const int bad_before = data_->warning[mjWARN_BADQACC].number;
  derived_time_ = data_->time;
  if (sensors) {
    model_->opt.disableflags &= ~mjDSBL_SENSOR;
  } else {
    model_->opt.disableflags |= mjDSBL_SENSOR;
  }
  mj_step(model_.get(), data_.get());
  const bool finite = Eigen::Map<const Eigen::VectorXd>(data_->qpos, model_->nq).allFinite() &&
                      Eigen::Map<const Eigen::VectorXd>(data_->qvel, model_->nv).allFinite();
  if (!finite || data_->warning[mjWARN_BADQACC].number != bad_before) {
    return StepStatus::kDiverged;
  }
  return StepStatus::kOk;
}

void Simulation::setExternalForce(int body, const Eigen::Vector3d& force_world) {
  double* wrench = data_->xfrc_applied + 6 * (body + 1);
  for (int i = 0; i < 3; ++i) {
    wrench[i] = force_world[i];
    wrench[3 + i] = 0.0;
  }
}

}  // namespace servowalk::sim
