#include "servowalk/wbc/task.hpp"

namespace servowalk::wbc {

Task::Task(int dimension, int nv)
    : e_(Eigen::VectorXd::Zero(dimension)),
      e_dot_(Eigen::VectorXd::Zero(dimension)),
      J_(Eigen::MatrixXd::Zero(dimension, nv)),
      Jdot_qdot_(Eigen::VectorXd::Zero(dimension)),
      a_ref_(Eigen::VectorXd::Zero(dimension)) {}

}  // namespace servowalk::wbc
