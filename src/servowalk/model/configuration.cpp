#include "servowalk/model/configuration.hpp"

#include <cmath>
#include <numbers>

namespace servowalk::model {

namespace {

// The left Jacobian of SO(3), V(ω) = I + (1 - cos θ)/θ² [ω]x + (θ - sin θ)/θ³ [ω]x², so that
// exp([v; ω]) has translation V v (Murray, Li & Sastry 1994, eq. 2.36). Series near θ = 0.
Eigen::Matrix3d leftJacobianSO3(const Eigen::Vector3d& w) {
  const double theta2 = w.squaredNorm();
  const Eigen::Matrix3d W = skew(w);
  double a = 0.0;
  double b = 0.0;
  if (theta2 < 1e-10) {
    a = 0.5 - theta2 / 24.0;
    b = 1.0 / 6.0 - theta2 / 120.0;
  } else {
    const double theta = std::sqrt(theta2);
    a = (1.0 - std::cos(theta)) / theta2;
    b = (theta - std::sin(theta)) / (theta2 * theta);
  }
  return Eigen::Matrix3d::Identity() + a * W + b * W * W;
}

// V(ω)⁻¹ = I - ½[ω]x + (1/θ²)(1 - θ sin θ / (2 (1 - cos θ))) [ω]x².
Eigen::Matrix3d leftJacobianInverseSO3(const Eigen::Vector3d& w) {
  const double theta2 = w.squaredNorm();
  const Eigen::Matrix3d W = skew(w);
  double c = 0.0;
  if (theta2 < 1e-10) {
    c = 1.0 / 12.0 + theta2 / 720.0;
  } else {
    const double theta = std::sqrt(theta2);
    c = (1.0 - theta * std::sin(theta) / (2.0 * (1.0 - std::cos(theta)))) / theta2;
  }
  return Eigen::Matrix3d::Identity() - 0.5 * W + c * W * W;
}

Eigen::Quaterniond baseQuaternion(const Eigen::Ref<const Eigen::VectorXd>& q) {
  return Eigen::Quaterniond(q[6], q[3], q[4], q[5]).normalized();
}

void storeBase(const Eigen::Vector3d& p, const Eigen::Quaterniond& quat,
               Eigen::Ref<Eigen::VectorXd> q) {
  q.head<3>() = p;
  q.segment<4>(3) = quat.normalized().coeffs();
}

}  // namespace

Eigen::VectorXd neutralConfiguration(const Model& model) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  q[6] = 1.0;
  return q;
}

void integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> q_out) {
  const Eigen::Quaterniond quat = baseQuaternion(q);
  const Eigen::Vector3d w = v.segment<3>(3);
  const double theta = w.norm();
  const Eigen::Quaterniond dquat =
      theta > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(theta, w / theta))
                  : Eigen::Quaterniond::Identity();
  const Eigen::Vector3d p = q.head<3>() + quat * (leftJacobianSO3(w) * v.head<3>());
  const int n = model.njoints();
  q_out.tail(n) = q.tail(n) + v.tail(n);
  storeBase(p, quat * dquat, q_out);
}

void difference(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                const Eigen::Ref<const Eigen::VectorXd>& q1, Eigen::Ref<Eigen::VectorXd> v_out) {
  const Eigen::Quaterniond quat0 = baseQuaternion(q0);
  Eigen::Quaterniond dquat = quat0.conjugate() * baseQuaternion(q1);
  if (dquat.w() < 0.0) {
    dquat.coeffs() = -dquat.coeffs();
  }
  const Eigen::AngleAxisd rotation(dquat);
  const Eigen::Vector3d w = rotation.angle() * rotation.axis();
  v_out.segment<3>(3) = w;
  v_out.head<3>() = leftJacobianInverseSO3(w) * (quat0.conjugate() * (q1.head<3>() - q0.head<3>()));
  const int n = model.njoints();
  v_out.tail(n) = q1.tail(n) - q0.tail(n);
}

Eigen::VectorXd randomConfiguration(const Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Eigen::VectorXd q(model.nq);
  q.head<3>() = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) * 0.5;
  Eigen::Vector4d quat(gauss(rng), gauss(rng), gauss(rng), gauss(rng));
  q.segment<4>(3) = quat.normalized();
  for (int j = 0; j < model.njoints(); ++j) {
    const double lower = std::isfinite(model.q_lower[j]) ? model.q_lower[j] : -std::numbers::pi;
    const double upper = std::isfinite(model.q_upper[j]) ? model.q_upper[j] : std::numbers::pi;
    q[7 + j] = lower + (upper - lower) * 0.5 * (unit(rng) + 1.0);
  }
  return q;
}

}  // namespace servowalk::model
