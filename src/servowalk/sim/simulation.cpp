#include "servowalk/sim/simulation.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstddef>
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
  mapJoints(scene_name);
  qpos_.resize(nq());
  qvel_.resize(nv());
}

// The robot's joints: those of the tree under the free joint's body. A joint equality makes its
// first joint follow its second (active ones, between two robot joints, the second not itself a
// follower: the scene writer resolves chains of mimics).
void Simulation::mapJoints(const std::string& scene_name) {
  const mjModel* m = model_.get();
  const int root = m->body_rootid[m->jnt_bodyid[0]];
  const auto robot = [&](int joint) { return m->body_rootid[m->jnt_bodyid[joint]] == root; };
  std::vector<bool> follows(m->njnt, false);
  std::vector<int> leaders;
  for (int e = 0; e < m->neq; ++e) {
    if (m->eq_type[e] != mjEQ_JOINT || m->eq_active[e] == 0 || m->eq_obj2id[e] < 0 ||
        !robot(m->eq_obj1id[e]) || !robot(m->eq_obj2id[e])) {
      continue;
    }
    const int joint = m->eq_obj1id[e];
    const int leader = m->eq_obj2id[e];
    const mjtNum* polycoef = m->eq_data + static_cast<std::ptrdiff_t>(mjNEQDATA) * e;
    follows[joint] = true;
    leaders.push_back(leader);
    followers_.push_back({m->jnt_qposadr[joint], m->jnt_dofadr[joint], m->jnt_qposadr[leader],
                          m->jnt_dofadr[leader], polycoef[0], polycoef[1]});
  }
  for (const int leader : leaders) {
    if (follows[leader]) {
      throw config::LoadError(scene_name, "equality",
                              "a joint equality follows a joint that itself follows another");
    }
  }
  for (int joint = 1; joint < m->njnt; ++joint) {
    if (robot(joint) && !follows[joint] &&
        (m->jnt_type[joint] == mjJNT_HINGE || m->jnt_type[joint] == mjJNT_SLIDE)) {
      dof_qpos_.push_back(m->jnt_qposadr[joint]);
      dof_qvel_.push_back(m->jnt_dofadr[joint]);
    }
  }
}

Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

int Simulation::nq() const {
  return 7 + static_cast<int>(dof_qpos_.size());
}
int Simulation::nv() const {
  return 6 + static_cast<int>(dof_qvel_.size());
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
  std::copy(qpos_.data(), qpos_.data() + 7, data_->qpos);
  std::copy(qvel_.data(), qvel_.data() + 6, data_->qvel);
  for (std::size_t k = 0; k < dof_qpos_.size(); ++k) {
    data_->qpos[dof_qpos_[k]] = qpos_[7 + static_cast<Eigen::Index>(k)];
    data_->qvel[dof_qvel_[k]] = qvel_[6 + static_cast<Eigen::Index>(k)];
  }
  for (const Follower& f : followers_) {
    data_->qpos[f.qpos] = f.offset + f.multiplier * data_->qpos[f.leader_qpos];
    data_->qvel[f.qvel] = f.multiplier * data_->qvel[f.leader_qvel];
  }
  mj_forward(model_.get(), data_.get());
  derived_time_ = data_->time;
}

void Simulation::state(Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v) const {
  q.head<7>() = Eigen::Map<const Eigen::Matrix<double, 7, 1>>(data_->qpos);
  v.head<6>() = Eigen::Map<const Eigen::Matrix<double, 6, 1>>(data_->qvel);
  for (std::size_t k = 0; k < dof_qpos_.size(); ++k) {
    q[7 + static_cast<Eigen::Index>(k)] = data_->qpos[dof_qpos_[k]];
    v[6 + static_cast<Eigen::Index>(k)] = data_->qvel[dof_qvel_[k]];
  }
  fromMujocoState(q, v, q, v);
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
  double* wrench = data_->xfrc_applied + static_cast<std::ptrdiff_t>(6) * (body + 1);
  for (int i = 0; i < 3; ++i) {
    wrench[i] = force_world[i];
    wrench[3 + i] = 0.0;
  }
}

}  // namespace servowalk::sim
