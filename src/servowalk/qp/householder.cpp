#include "servowalk/qp/householder.hpp"

#include <cmath>
#include <limits>

namespace servowalk::qp {

double makeReflection(Eigen::Ref<Eigen::VectorXd> x, double below, double& tau) {
  const double head = x(0);
  x(0) = 1.0;
  auto tail = x.tail(x.size() - 1);
  if (below <= std::numeric_limits<double>::min()) {
    tau = 0.0;
    tail.setZero();
    return head;
  }
  const double beta = std::copysign(std::sqrt(head * head + below), -head);
  tail *= 1.0 / (head - beta);
  tau = (beta - head) / beta;
  return beta;
}

}  // namespace servowalk::qp
