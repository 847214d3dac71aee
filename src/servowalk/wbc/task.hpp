#pragma once

#include <Eigen/Core>

#include "servowalk/model/data.hpp"

namespace servowalk::wbc {

// One task of the whole-body QP, after TSID: it knows its error e, its rate ė, its Jacobian J
// (dimension x nv) and J̇q̇, so that ë = J q̈ + J̇q̇. Gains and weights belong to the
// formulation that holds it (WholeBodyQp). All members are sized by the constructor, and
// update() writes them in place without allocating.
class Task {
 public:
  explicit Task(int dimension, int nv);
  virtual ~Task() = default;
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;

  // Recomputes e, ė, J, J̇q̇ and ë_ref at the configuration q and velocity v, whose
  // model::forwardKinematics and model::centerOfMass are already in `data`.
  virtual void update(const model::Model& model, const model::Data& data, const Eigen::VectorXd& q,
                      const Eigen::VectorXd& v) = 0;

  [[nodiscard]] int dimension() const { return static_cast<int>(e_.size()); }
  [[nodiscard]] const Eigen::VectorXd& error() const { return e_; }
  [[nodiscard]] const Eigen::VectorXd& errorRate() const { return e_dot_; }
  [[nodiscard]] const Eigen::MatrixXd& jacobian() const { return J_; }
  [[nodiscard]] const Eigen::VectorXd& jdotQdot() const { return Jdot_qdot_; }
  // Feed-forward acceleration of the reference, ë_ref in ë* = -K e - D ė + ë_ref.
  [[nodiscard]] const Eigen::VectorXd& referenceAcceleration() const { return a_ref_; }

 protected:
  Eigen::VectorXd e_;
  Eigen::VectorXd e_dot_;
  Eigen::MatrixXd J_;
  Eigen::VectorXd Jdot_qdot_;
  Eigen::VectorXd a_ref_;
};

}  // namespace servowalk::wbc
