#include "servowalk/wbc/controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "servowalk/model/center_of_mass.hpp"
#include "servowalk/model/configuration.hpp"
#include "servowalk/model/crba.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/model/rnea.hpp"

namespace servowalk::wbc {

namespace {

std::vector<ContactSurface> soles(const model::RobotModule& robot) {
  const auto surface = [&](const model::Foot& foot) {
    return ContactSurface(foot.frame, foot.length, foot.width, robot.friction);
  };
  return {surface(robot.left_foot), surface(robot.right_foot)};
}

// The frame of the floating base's root link: the frame named after body 0, on it.
int rootFrame(const model::Model& model) {
  return *model.findFrame(model.body_names[0]);
}

TaskGains gainsFor(int dimension, const TaskSetting& setting) {
  return TaskGains::uniform(dimension, setting.stiffness, setting.weight);
}

}  // namespace

WholeBodyController::WholeBodyController(const model::RobotModule& robot,
                                         const ControllerSettings& settings)
    : robot_(robot),
      model_(robot.model),
      settings_(settings),
      data_(model_),
      posture_(std::make_unique<PostureTask>(model_)),
      com_(std::make_unique<ComTask>(model_)),
      feet_{std::make_unique<FramePoseTask>(model_, robot.left_foot.frame),
            std::make_unique<FramePoseTask>(model_, robot.right_foot.frame)},
      torso_(std::make_unique<FramePoseTask>(model_, robot.torso)),
      pelvis_(std::make_unique<FramePoseTask>(model_, rootFrame(model_))),
      hands_{std::make_unique<FramePoseTask>(model_, robot.left_hand),
             std::make_unique<FramePoseTask>(model_, robot.right_hand)},
      qp_(model_, soles(robot), settings.qp),
      landing_normal_force_(model_.totalMass() * model_.gravity.norm()),
      leaving_normal_force_(kLeavingForceBound * landing_normal_force_),
      q_(model::neutralConfiguration(model_)),
      v_(Eigen::VectorXd::Zero(model_.nv)),
      q_next_(model_.nq),
      dq_(model_.nv),
      qdd_(Eigen::VectorXd::Zero(model_.nv)) {
  qp_.addTask(*posture_, gainsFor(model_.njoints(), settings.posture));
  qp_.addTask(*com_, gainsFor(3, settings.com));
  for (auto& foot : feet_) {
    qp_.addTask(*foot, gainsFor(6, settings.foot));
  }
  for (auto [task, setting] :
       {std::pair{torso_.get(), settings.torso}, std::pair{pelvis_.get(), settings.pelvis}}) {
    TaskGains orientation = gainsFor(6, setting);
    orientation.weights.head<3>().setZero();
    qp_.addTask(*task, orientation);
  }
  for (auto& hand : hands_) {
    qp_.addTask(*hand, gainsFor(6, settings.hand));
  }
  const int nj = model_.njoints();
  command_.q_desired = Eigen::VectorXd::Zero(nj);
  command_.v_desired = Eigen::VectorXd::Zero(nj);
  command_.tau = Eigen::VectorXd::Zero(nj);
  command_.stiffness = Eigen::VectorXd::Zero(nj);
  command_.damping = Eigen::VectorXd::Zero(nj);
  const double share = settings.mode == ControlMode::kTorque ? settings.torque_feedback_ratio : 1.0;
  for (const model::JointDrive& drive : robot.drives) {
    command_.stiffness[drive.joint] = share * drive.kp;
    command_.damping[drive.joint] = share * drive.kd;
  }
  tau_feedforward_ = Eigen::VectorXd::Zero(nj);
}

void applyModuleTaskGains(const model::RobotModule& robot, const std::set<std::string>& kept,
                          ControllerSettings& settings) {
  const std::map<std::string, TaskSetting*> tasks{
      {"posture", &settings.posture}, {"com", &settings.com},       {"foot", &settings.foot},
      {"torso", &settings.torso},     {"pelvis", &settings.pelvis}, {"hand", &settings.hand}};
  for (const auto& [task, gains] : robot.task_gains) {
    TaskSetting& setting = *tasks.at(task);
    if (gains.stiffness && kept.count(task + ".stiffness") == 0) {
      setting.stiffness = *gains.stiffness;
    }
    if (gains.weight && kept.count(task + ".weight") == 0) {
      setting.weight = *gains.weight;
    }
  }
}

TaskGains& WholeBodyController::gains(const Task& task) {
  const int index = qp_.indexOf(task);
  if (index < 0) {
    throw std::invalid_argument("WholeBodyController::gains: task not in the QP");
  }
  return qp_.gains(index);
}

void WholeBodyController::reset(const RobotState& measured, double t) {
  q_ = measured.q;
  v_ = measured.v;
  updateKinematics(q_, v_);
  posture_->setReference(robot_.half_sitting.tail(model_.njoints()));
  com_->setReference(data_.p_world_com, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  for (auto* task : {feet_[0].get(), feet_[1].get(), torso_.get(), pelvis_.get(), hands_[0].get(),
                     hands_[1].get()}) {
    task->setReference(model::framePlacement(model_, data_, task->frame()));
  }
  for (ContactRamp& ramp : ramps_) {
    ramp = {ContactRamp::Phase::kOn, t};
  }
  command_.q_desired = q_.tail(model_.njoints());
  command_.v_desired = v_.tail(model_.njoints());
  command_.tau.setZero();
  tau_feedforward_.setZero();
  zmp_distribution_ = 0.0;
  prepared_ = false;
}

void WholeBodyController::addContact(Foot foot, double t) {
  ContactRamp& ramp = ramps_[static_cast<int>(foot)];
  if (ramp.phase == ContactRamp::Phase::kOff || ramp.phase == ContactRamp::Phase::kRampOut) {
    ramp = {ContactRamp::Phase::kRampIn, t};
  }
}

void WholeBodyController::removeContact(Foot foot, double t) {
  ContactRamp& ramp = ramps_[static_cast<int>(foot)];
  if (ramp.phase == ContactRamp::Phase::kOn || ramp.phase == ContactRamp::Phase::kRampIn) {
    ramp = {ContactRamp::Phase::kRampOut, t};
  }
}

bool WholeBodyController::inContact(Foot foot) const {
  return ramps_[static_cast<int>(foot)].phase != ContactRamp::Phase::kOff;
}

void WholeBodyController::updateContacts(double t) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // While a foot lands or leaves, the load follows the ZMP between the soles; otherwise the QP
  // keeps its even split, which a step of the ZMP (a task starting) leaves in place. A landing
  // foot, whose bound starts at 0, is split by the ZMP at once; a foot leaving a double
  // support that had the even split fades to the ZMP's over its ramp.
  bool leaving = false;
  bool landing = false;
  for (int c = 0; c < 2; ++c) {
    ContactRamp& ramp = ramps_[c];
    // A ramp that ends at this tick ends now, whatever the rounding of t - start: the walk
    // releases a sole over a double support as long as the ramp, and its swing starts then.
    constexpr double kTimeTolerance = 1e-9;  // s, far below any control period
    const double elapsed = t - ramp.start;
    const double s = elapsed >= settings_.contact_ramp_time - kTimeTolerance
                         ? 1.0
                         : std::clamp(elapsed / settings_.contact_ramp_time, 0.0, 1.0);
    if (ramp.phase == ContactRamp::Phase::kRampIn && s >= 1.0) {
      ramp.phase = ContactRamp::Phase::kOn;
    } else if (ramp.phase == ContactRamp::Phase::kRampOut && s >= 1.0) {
      ramp.phase = ContactRamp::Phase::kOff;
    }
    switch (ramp.phase) {
      case ContactRamp::Phase::kOff:
        qp_.setContact(c, false, 0.0);
        break;
      case ContactRamp::Phase::kRampIn:
        qp_.setContact(c, true, s * landing_normal_force_);
        landing = true;
        break;
      case ContactRamp::Phase::kOn:
        qp_.setContact(c, true, kInf);
        break;
      case ContactRamp::Phase::kRampOut:
        qp_.setContact(c, true, (1.0 - s) * leaving_normal_force_);
        leaving = true;
        break;
    }
  }
  const double rate = settings_.dt / settings_.contact_ramp_time;
  zmp_distribution_ =
      landing ? 1.0 : std::clamp(zmp_distribution_ + (leaving ? rate : -rate), 0.0, 1.0);
  qp_.distributeByZmp(zmp_distribution_);
}

void WholeBodyController::updateKinematics(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  model::forwardKinematics(model_, data_, q, v);
  model::crba(model_, data_);
  model::nonLinearEffects(model_, data_);
  model::centerOfMass(model_, data_);
}

const model::Data& WholeBodyController::prepare(const RobotState& measured) {
  if (settings_.mode == ControlMode::kTorque) {
    updateKinematics(measured.q, measured.v);
    prepared_ = true;
  } else if (settings_.base_correction > 0.0) {
    model::forwardKinematics(model_, data_, q_, v_);
    model::centerOfMass(model_, data_);
  } else {
    updateKinematics(q_, v_);
    prepared_ = true;
  }
  return data_;
}

const Command& WholeBodyController::tick(const RobotState& measured, double t) {
  const bool torque_mode = settings_.mode == ControlMode::kTorque;
  const Eigen::VectorXd& q = torque_mode ? measured.q : q_;
  const Eigen::VectorXd& v = torque_mode ? measured.v : v_;
  if (!torque_mode && correctBase(measured)) {
    prepared_ = false;
  }
  updateContacts(t);
  if (!prepared_) {
    updateKinematics(q, v);
  }
  prepared_ = false;
  last_status_ = qp_.solve(model_, data_, q, v, settings_.dt);
  const bool ok = last_status_ == qp::Status::kOptimal && qp_.jointSpaceAcceleration().allFinite();
  if (ok) {
    qdd_ = qp_.jointSpaceAcceleration();
  } else {
    ++qp_failures_;
    qdd_ = -v_ / settings_.fallback_time;
  }
  integrate(qdd_);
  writeCommand(!ok);
  return command_;
}

bool WholeBodyController::correctBase(const RobotState& measured) {
  const double share = settings_.base_correction;
  if (share <= 0.0) {
    return false;
  }
  model::difference(model_, q_, measured.q, dq_);
  dq_.head<6>() *= share;
  dq_.tail(model_.njoints()).setZero();
  model::integrate(model_, q_, dq_, q_next_);
  q_ = q_next_;
  v_.head<6>() += share * (measured.v.head<6>() - v_.head<6>());
  return true;
}

void WholeBodyController::integrate(const Eigen::VectorXd& qdd) {
  // Semi-implicit Euler on the manifold: v ← v + q̈ dt, q ← q ⊕ v dt.
  v_ += settings_.dt * qdd;
  dq_ = settings_.dt * v_;
  model::integrate(model_, q_, dq_, q_next_);
  q_ = q_next_;
}

void WholeBodyController::writeCommand(bool fallback) {
  const int nj = model_.njoints();
  command_.fallback = fallback;
  command_.q_desired = q_.tail(nj);
  command_.v_desired = v_.tail(nj);
  if (!fallback) {
    tau_feedforward_ = qp_.torques();
  }
  command_.tau = tau_feedforward_;
}

}  // namespace servowalk::wbc
