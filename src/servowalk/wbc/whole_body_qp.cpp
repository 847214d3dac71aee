#include "servowalk/wbc/whole_body_qp.hpp"

#include <cmath>
#include <limits>

#include "servowalk/model/frames.hpp"

namespace servowalk::wbc {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kG = ContactSurface::kGenerators;

qp::Dimensions dimensionsFor(const model::Model& model, int contacts) {
  return {model.nv + kG * contacts, 6, 6 * contacts + model.njoints() + contacts};
}

}  // namespace

WholeBodyQp::WholeBodyQp(const model::Model& model, std::vector<ContactSurface> contacts,
                         const Settings& settings)
    : settings_(settings),
      nv_(model.nv),
      damper_(model, settings.joint_limits),
      problem_(dimensionsFor(model, static_cast<int>(contacts.size()))),
      solver_(dimensionsFor(model, static_cast<int>(contacts.size()))),
      desired_(Eigen::VectorXd::Zero(model.nv)),
      qdd_(Eigen::VectorXd::Zero(model.nv)),
      lambda_(Eigen::VectorXd::Zero(kG * static_cast<int>(contacts.size()))),
      tau_(Eigen::VectorXd::Zero(model.njoints())) {
  for (ContactSurface& surface : contacts) {
    Contact c{surface};
    c.J = Eigen::MatrixXd::Zero(6, model.nv);
    c.JtG = Eigen::MatrixXd::Zero(model.nv, kG);
    c.G.setZero();
    contacts_.push_back(std::move(c));
  }
  solver_.options().max_iterations = settings.max_iterations;
}

int WholeBodyQp::addTask(Task& task, const TaskGains& gains) {
  entries_.push_back({&task, gains});
  if (task.dimension() > desired_.size()) {
    desired_.resize(task.dimension());
  }
  if (task.dimension() > weighted_J_.rows()) {
    weighted_J_.resize(task.dimension(), nv_);
  }
  return taskCount() - 1;
}

int WholeBodyQp::indexOf(const Task& task) const {
  for (int i = 0; i < taskCount(); ++i) {
    if (entries_[i].task == &task) {
      return i;
    }
  }
  return -1;
}

void WholeBodyQp::setContact(int contact, bool active, double max_normal_force) {
  contacts_[contact].active = active;
  contacts_[contact].max_normal_force = max_normal_force;
}

qp::Status WholeBodyQp::solve(const model::Model& model, const model::Data& data,
                              const Eigen::VectorXd& q, const Eigen::VectorXd& v, double dt) {
  buildCost(model, data, q, v);
  buildContacts(model, data);
  buildDynamics(model, data);
  buildAnkleTorques();
  buildBounds(model, q, v, dt);
  // Warm start from the previous tick's active set (the solver allows this aliasing).
  const qp::Result& result = solver_.solve(problem_, solver_.result().active_set);
  if (result.status == qp::Status::kOptimal) {
    extractSolution(model, data);
  }
  return result.status;
}

void WholeBodyQp::buildCost(const model::Model& model, const model::Data& data,
                            const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  problem_.H.setZero();
  problem_.g.setZero();
  auto H_qq = problem_.H.topLeftCorner(nv_, nv_);
  auto g_q = problem_.g.head(nv_);
  for (Entry& entry : entries_) {
    Task& task = *entry.task;
    task.update(model, data, q, v);
    const TaskGains& k = entry.gains;
    const int m = task.dimension();
    auto residual = desired_.head(m);
    // J q̈ - (ë* - J̇q̇): the residual's constant part, J̇q̇ - ë*.
    residual = task.jdotQdot() - task.referenceAcceleration() +
               k.stiffness.cwiseProduct(task.error()) + k.damping.cwiseProduct(task.errorRate());
    const Eigen::MatrixXd& J = task.jacobian();
    auto WJ = weighted_J_.topRows(m);
    WJ.noalias() = k.weights.asDiagonal() * J;
    H_qq.noalias() += J.transpose() * WJ;
    residual.array() *= k.weights.array();
    g_q.noalias() += J.transpose() * residual;
  }
  problem_.H.diagonal().head(nv_).array() += settings_.acceleration_regularisation;
  problem_.H.diagonal().tail(kG * contactCount()).array() += settings_.force_regularisation;
}

void WholeBodyQp::buildContacts(const model::Model& model, const model::Data& data) {
  using model::Reference;
  for (int c = 0; c < contactCount(); ++c) {
    Contact& contact = contacts_[c];
    const int frame = contact.surface.frame();
    const model::SE3 X_world_surface = model::framePlacement(model, data, frame);
    contact.R_world_surface = X_world_surface.R;
    contact.surface.generators(X_world_surface, contact.G);
    model::frameJacobian(model, data, frame, Reference::kLocalWorldAligned, contact.J);
    contact.Jdot_qdot = model::frameJdotQdot(model, data, frame, Reference::kLocalWorldAligned);
    contact.velocity = model::frameVelocity(model, data, frame, Reference::kLocalWorldAligned);
    contact.JtG.noalias() = contact.J.transpose() * contact.G;

    const int row = 6 * c;
    problem_.C.block(row, 0, 6, nv_) = contact.J;
    const model::Vector6d rhs = -contact.Jdot_qdot - settings_.contact_damping * contact.velocity;
    problem_.l.segment<6>(row) = contact.active ? rhs : model::Vector6d::Constant(-kInf);
    problem_.u.segment<6>(row) = contact.active ? rhs : model::Vector6d::Constant(kInf);

    // Normal force: n · Σ f_k, n the surface normal in the world.
    const int normal_row = 6 * contactCount() + model.njoints() + c;
    const Eigen::Vector3d normal = X_world_surface.R.col(2);
    problem_.C.block(normal_row, nv_ + kG * c, 1, kG) = normal.transpose() * contact.G.topRows<3>();
    problem_.l[normal_row] = 0.0;
    problem_.u[normal_row] = contact.active ? contact.max_normal_force : kInf;
  }
}

void WholeBodyQp::buildDynamics(const model::Model& model, const model::Data& data) {
  const int nj = model.njoints();
  const int torque_row = 6 * contactCount();
  problem_.A.leftCols(nv_) = data.M.topRows<6>();
  problem_.b = -data.nle.head<6>();
  problem_.C.block(torque_row, 0, nj, nv_) = data.M.bottomRows(nj);
  for (int c = 0; c < contactCount(); ++c) {
    problem_.A.block(0, nv_ + kG * c, 6, kG) = -contacts_[c].JtG.topRows<6>();
    problem_.C.block(torque_row, nv_ + kG * c, nj, kG) = -contacts_[c].JtG.bottomRows(nj);
  }
  problem_.l.segment(torque_row, nj) = -model.tau_max - data.nle.tail(nj);
  problem_.u.segment(torque_row, nj) = model.tau_max - data.nle.tail(nj);
}

void WholeBodyQp::buildAnkleTorques() {
  int active = 0;
  for (const Contact& contact : contacts_) {
    active += contact.active ? 1 : 0;
  }
  if (zmp_distribution_ <= 0.0 || settings_.ankle_torque_weight <= 0.0 || active < 2) {
    return;
  }
  // The split answers to w_τ's ratio to ε_λ, so the share fades w_τ geometrically, over the
  // decades between w_τ and a hundredth of ε_λ.
  const double floor = 1e-2 * settings_.force_regularisation / settings_.ankle_torque_weight;
  const double weight = settings_.ankle_torque_weight * std::pow(floor, 1.0 - zmp_distribution_);
  for (int c = 0; c < contactCount(); ++c) {
    const Contact& contact = contacts_[c];
    if (!contact.active) {
      continue;
    }
    // The torque about the sole's x and y: T λ, T = [x y]ᵀ G_τ.
    const Eigen::Matrix<double, 2, kG> T =
        contact.R_world_surface.leftCols<2>().transpose() * contact.G.bottomRows<3>();
    problem_.H.block<kG, kG>(nv_ + kG * c, nv_ + kG * c).noalias() += weight * T.transpose() * T;
  }
}

void WholeBodyQp::buildBounds(const model::Model& model, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& v, double dt) {
  const int nj = model.njoints();
  problem_.x_lower.head<6>().setConstant(-kInf);
  problem_.x_upper.head<6>().setConstant(kInf);
  damper_.bounds(q.tail(nj), v.tail(nj), dt, problem_.x_lower.segment(6, nj),
                 problem_.x_upper.segment(6, nj));
  for (int c = 0; c < contactCount(); ++c) {
    problem_.x_lower.segment<kG>(nv_ + kG * c).setZero();
    problem_.x_upper.segment<kG>(nv_ + kG * c).setConstant(contacts_[c].active ? kInf : 0.0);
  }
}

void WholeBodyQp::extractSolution(const model::Model& model, const model::Data& data) {
  const Eigen::VectorXd& x = solver_.result().x;
  const int nj = model.njoints();
  qdd_ = x.head(nv_);
  lambda_ = x.tail(kG * contactCount());
  tau_.noalias() = data.M.bottomRows(nj) * qdd_;
  tau_ += data.nle.tail(nj);
  for (int c = 0; c < contactCount(); ++c) {
    tau_.noalias() -= contacts_[c].JtG.bottomRows(nj) * lambda_.segment<kG>(kG * c);
  }
}

model::Vector6d WholeBodyQp::contactWrench(int contact) const {
  return contacts_[contact].G * lambda_.segment<kG>(kG * contact);
}

}  // namespace servowalk::wbc
