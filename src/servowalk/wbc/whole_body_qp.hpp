#pragma once

#include <vector>

#include "servowalk/qp/dual_active_set_solver.hpp"
#include "servowalk/wbc/contact_surface.hpp"
#include "servowalk/wbc/joint_limit_damper.hpp"
#include "servowalk/wbc/task.hpp"
#include "servowalk/wbc/task_gains.hpp"

namespace servowalk::wbc {

// The acceleration-resolved weighted QP of the whole-body controller (Vaillant et al. 2016,
// as in Agravante & Chaumette). Variables x = [q̈ (nv); λ (16 per contact surface)]:
//   min Σ_k w_k ‖J_k q̈ + J̇_k q̇ - ë*_k‖² + ε_q ‖q̈‖² + ε_λ ‖λ‖² + w_τ Σ_c ‖τ_c,xy‖²
//   s.t. M_b q̈ + h_b = Σ_c (J_cᵀ G_c)_b λ_c                (floating-base dynamics, 6 rows)
//        J_c q̈ + J̇_c q̇ = -k_c v_c for each active contact  (velocity-damped contact)
//        -τ_max <= M_j q̈ + h_j - Σ_c (J_cᵀ G_c)_j λ_c <= τ_max
//        0 <= n_c · f_c <= F_max,c (the normal force bound that ramps contacts in and out)
//        λ >= 0 (λ = 0 on an inactive contact), joint-limit damper bounds on q̈_j.
// Sized once for its contact surfaces, whether active or not, so that a contact switch
// changes bounds only and never allocates.
class WholeBodyQp {
 public:
  struct Settings {
    double acceleration_regularisation = 1e-6;  // ε_q
    double force_regularisation = 1e-6;         // ε_λ, 1/N^2
    // w_τ, 1/(N m)^2, faded by distributeByZmp's share, with two contacts or more: the
    // contact torques about each sole's x and y axes at its centre. The net wrench fixes only
    // the forces' sum and the ZMP; this cost splits them as the ZMP lies between the soles
    // (Kajita et al. 2010's distribution), so that a landing foot is loaded as the ZMP moves
    // onto it, not at once as ε_λ alone would.
    double ankle_torque_weight = 1e-3;
    double contact_damping = 20.0;  // k_c, 1/s
    JointLimitDamper::Settings joint_limits;
    int max_iterations = 500;
  };

  WholeBodyQp(const model::Model& model, std::vector<ContactSurface> contacts,
              const Settings& settings);

  // Adds a task (kept by reference: it must outlive the QP); returns its index.
  int addTask(Task& task, const TaskGains& gains);
  [[nodiscard]] TaskGains& gains(int task) { return entries_[task].gains; }
  // Index of a task added with addTask; -1 when it was not.
  [[nodiscard]] int indexOf(const Task& task) const;
  [[nodiscard]] int taskCount() const { return static_cast<int>(entries_.size()); }
  [[nodiscard]] const Task& task(int index) const { return *entries_[index].task; }

  // A contact is either out (free surface), or in with its normal force at most
  // max_normal_force (N; +infinity for no bound).
  void setContact(int contact, bool active, double max_normal_force);
  [[nodiscard]] bool contactActive(int contact) const { return contacts_[contact].active; }
  // How much of the ankle-torque cost (Settings::ankle_torque_weight) splits the load, in
  // [0, 1]: at s the weight is w_τ f^(1 − s), f = 1e-2 ε_λ / w_τ, and 0 at s = 0.
  void distributeByZmp(double share) { zmp_distribution_ = share; }
  [[nodiscard]] int contactCount() const { return static_cast<int>(contacts_.size()); }
  [[nodiscard]] const ContactSurface& contactSurface(int c) const { return contacts_[c].surface; }

  // Updates the tasks and solves at (q, v), whose forwardKinematics, crba, nonLinearEffects
  // and centerOfMass are in `data`. dt (s) is the control period for the limit bounds.
  qp::Status solve(const model::Model& model, const model::Data& data, const Eigen::VectorXd& q,
                   const Eigen::VectorXd& v, double dt);

  // The last optimal solution.
  [[nodiscard]] const Eigen::VectorXd& jointSpaceAcceleration() const { return qdd_; }
  [[nodiscard]] const Eigen::VectorXd& torques() const { return tau_; }  // njoints, N m
  // Contact wrench [f; τ] on the robot at the surface's frame, world axes (N, N m).
  [[nodiscard]] model::Vector6d contactWrench(int contact) const;
  [[nodiscard]] const qp::Result& result() const { return solver_.result(); }
  [[nodiscard]] const qp::Problem& problem() const { return problem_; }

 private:
  struct Entry {
    Task* task;
    TaskGains gains;
  };
  struct Contact {
    ContactSurface surface;
    bool active = false;
    double max_normal_force = 0.0;
    ContactSurface::GeneratorMatrix G = ContactSurface::GeneratorMatrix::Zero();
    Eigen::MatrixXd J{};    // 6 x nv, world-aligned at the contact frame
    Eigen::MatrixXd JtG{};  // nv x 16
    model::Vector6d Jdot_qdot = model::Vector6d::Zero();
    model::Vector6d velocity = model::Vector6d::Zero();
    Eigen::Matrix3d R_world_surface = Eigen::Matrix3d::Identity();  // of the last build
  };

  void buildCost(const model::Model& model, const model::Data& data, const Eigen::VectorXd& q,
                 const Eigen::VectorXd& v);
  void buildContacts(const model::Model& model, const model::Data& data);
  void buildDynamics(const model::Model& model, const model::Data& data);
  void buildAnkleTorques();
  void buildBounds(const model::Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                   double dt);
  void extractSolution(const model::Model& model, const model::Data& data);

  Settings settings_;
  int nv_;
  std::vector<Entry> entries_;
  std::vector<Contact> contacts_;
  JointLimitDamper damper_;
  qp::Problem problem_;
  qp::DualActiveSetSolver solver_;
  double zmp_distribution_ = 0.0;
  Eigen::VectorXd desired_;     // scratch: the constant part of one task's residual
  Eigen::MatrixXd weighted_J_;  // scratch: W J of one task
  Eigen::VectorXd qdd_;
  Eigen::VectorXd lambda_;
  Eigen::VectorXd tau_;
};

}  // namespace servowalk::wbc
