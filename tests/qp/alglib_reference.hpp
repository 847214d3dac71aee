#pragma once

#include <Eigen/Core>
#include <memory>

#include "servowalk/qp/problem.hpp"

namespace servowalk::qp::testing {

// ALGLIB's dense QP (minqp, libalglib-dev), the independent reference solver of the tests
// and the benchmark. Equalities are passed as rows with al = au.
class AlglibQp {
 public:
  enum class Algorithm { kDenseIpm, kDenseAul, kBleic };

  // `tolerance` is the stopping tolerance handed to the chosen ALGLIB algorithm.
  explicit AlglibQp(const Dimensions& dimensions, double tolerance = 1e-12,
                    Algorithm algorithm = Algorithm::kDenseIpm);
  AlglibQp(AlglibQp&&) noexcept;
  AlglibQp& operator=(AlglibQp&&) noexcept;
  ~AlglibQp();

  // Solves the problem; false unless ALGLIB reports convergence.
  bool solve(const Problem& problem);
  [[nodiscard]] const Eigen::VectorXd& x() const { return x_; }

 private:
  struct State;
  std::unique_ptr<State> state_;
  Eigen::VectorXd x_;
};

}  // namespace servowalk::qp::testing
