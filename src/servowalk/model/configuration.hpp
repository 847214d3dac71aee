#pragma once

#include <random>

#include "servowalk/model/model.hpp"

namespace servowalk::model {

// The configuration with the base at the origin, identity orientation and joints at zero.
[[nodiscard]] Eigen::VectorXd neutralConfiguration(const Model& model);

// q ⊕ v: the configuration reached from q by moving at velocity v for one second. The base
// moves by the SE(3) exponential of its body-frame twist (Murray, Li & Sastry 1994, eq. 2.36);
// joints add. The quaternion is normalised.
void integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> q_out);

// q1 ⊖ q0: the velocity v such that integrate(q0, v) = q1 (the SE(3) logarithm for the base).
void difference(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                const Eigen::Ref<const Eigen::VectorXd>& q1, Eigen::Ref<Eigen::VectorXd> v_out);

// A random configuration: base within a 1 m cube with a uniformly random orientation, joints
// uniform within their limits (within ±π for unlimited ones).
[[nodiscard]] Eigen::VectorXd randomConfiguration(const Model& model, std::mt19937& rng);

}  // namespace servowalk::model
