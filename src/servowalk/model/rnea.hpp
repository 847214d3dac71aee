#pragma once

#include "servowalk/model/data.hpp"

namespace servowalk::model {

// Recursive Newton-Euler inverse dynamics (Featherstone 2008, §5.3, in world coordinates):
// data.tau = M(q) q̈ + C(q, q̇) q̇ + g(q), armature included. Runs its own forward pass.
void rnea(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
          const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Ref<const Eigen::VectorXd>& a);

// data.nle = C(q, q̇) q̇ + g(q), the inverse dynamics at q̈ = 0, from the state set by
// forwardKinematics(model, data, q, v) (the backward pass only).
void nonLinearEffects(const Model& model, Data& data);

}  // namespace servowalk::model
