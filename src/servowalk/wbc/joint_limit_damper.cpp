#include "servowalk/wbc/joint_limit_damper.hpp"

#include <cmath>
#include <limits>

namespace servowalk::wbc {

namespace {

// The largest velocity allowed towards a limit at distance d, capturing ξ on entry.
double damperSpeed(double d, double d_i, double d_s, double speed_towards, double offset,
                   double& xi) {
  if (d >= d_i) {
    xi = 0.0;
    return std::numeric_limits<double>::infinity();
  }
  if (xi == 0.0) {
    xi = std::max(speed_towards, 0.0) * (d_i - d_s) / std::max(d - d_s, 1e-9) + offset;
  }
  return xi * (d - d_s) / (d_i - d_s);
}

}  // namespace

JointLimitDamper::JointLimitDamper(const model::Model& model, const Settings& settings)
    : settings_(settings),
      q_lower_(model.q_lower),
      q_upper_(model.q_upper),
      v_max_(model.v_max),
      xi_lower_(Eigen::VectorXd::Zero(model.njoints())),
      xi_upper_(Eigen::VectorXd::Zero(model.njoints())) {}

void JointLimitDamper::bounds(const Eigen::Ref<const Eigen::VectorXd>& q_joints,
                              const Eigen::Ref<const Eigen::VectorXd>& v_joints, double dt,
                              Eigen::Ref<Eigen::VectorXd> lower,
                              Eigen::Ref<Eigen::VectorXd> upper) {
  for (int j = 0; j < q_joints.size(); ++j) {
    const double q = q_joints[j];
    const double v = v_joints[j];
    double v_low = -v_max_[j];
    double v_high = v_max_[j];
    if (std::isfinite(q_lower_[j]) && std::isfinite(q_upper_[j])) {
      const double range = q_upper_[j] - q_lower_[j];
      const double d_i = settings_.interval * range;
      const double d_s = settings_.safety * range;
      const double offset = settings_.damping_offset;
      v_low = std::max(v_low, -damperSpeed(q - q_lower_[j], d_i, d_s, -v, offset, xi_lower_[j]));
      v_high = std::min(v_high, damperSpeed(q_upper_[j] - q, d_i, d_s, v, offset, xi_upper_[j]));
    }
    upper[j] = (v_high - v) / dt;
    lower[j] = std::min((v_low - v) / dt, upper[j]);
  }
}

}  // namespace servowalk::wbc
