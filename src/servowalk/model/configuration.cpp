#include "servowalk/model/configuration.hpp"

#include <cmath>
#include <numbers>

#include "servowalk/model/so3.hpp"

namespace servowalk::model {

namespace {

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
  const Eigen::Quaterniond dquat = theta > 0.0
                                       ? Eigen::Quaterniond(Eigen::AngleAxisd(theta, w / theta))
                                       : Eigen::Quaterniond::Identity();
  const Eigen::Vector3d p = q.head<3>() + quat * (so3LeftJacobian(w) * v.head<3>());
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
  v_out.head<3>() = so3LeftJacobianInverse(w) * (quat0.conjugate() * (q1.head<3>() - q0.head<3>()));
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
