#pragma once

#include <Eigen/Core>

namespace servowalk::qp {

// The index after v's last nonzero entry, looked for down to `floor` only (floor if none lies
// past it): a constraint row over a leading block of the variables (the accelerations of a
// whole-body QP) is zero from there on, which the factors keep as zeros of their own.
[[nodiscard]] int nonzeroEnd(const Eigen::Ref<const Eigen::VectorXd>& v, int floor);

}  // namespace servowalk::qp
