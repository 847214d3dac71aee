// Interaction matrices against finite differences of the features they describe.
#include "servowalk/vision/interaction_matrix.hpp"

#include <gtest/gtest.h>

#include <random>

#include "servowalk/model/so3.hpp"
#include "servowalk/model/spatial.hpp"
#include "servowalk/vision/pinhole_camera.hpp"

namespace servowalk::vision {
namespace {

// Central differences with this step: truncation ~1e-12, round-off ~1e-10.
constexpr double kStep = 1e-6;
constexpr double kTolerance = 1e-6;

Eigen::Vector3d gaussian3(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return {g(rng), g(rng), g(rng)};
}

Eigen::Matrix3d expSO3(const Eigen::Vector3d& r) {
  const double angle = r.norm();
  return angle > 0 ? Eigen::AngleAxisd(angle, r / angle).toRotationMatrix()
                   : Eigen::Matrix3d::Identity();
}

// A static point, at P0 in the camera frame at t = 0, seen from the camera moving at the
// constant body twist [v; ω]: X(t) = exp(t ξ) = (exp(t [ω]x), V(t ω) v t).
Eigen::Vector3d pointInCamera(const Eigen::Vector3d& P0, const model::Vector6d& twist, double t) {
  const Eigen::Matrix3d R = expSO3(t * twist.tail<3>());
  const Eigen::Vector3d p = model::so3LeftJacobian(t * twist.tail<3>()) * twist.head<3>() * t;
  return R.transpose() * (P0 - p);
}

// Chaumette & Hutchinson 2006, eq. (11), written out, at random points.
TEST(PointInteractionMatrix, EqualsTheClosedFormAtRandomPoints) {
  std::mt19937 rng(51);
  std::uniform_real_distribution<double> image(-0.8, 0.8);
  std::uniform_real_distribution<double> depth(0.1, 5.0);
  for (int trial = 0; trial < 50; ++trial) {
    const double x = image(rng);
    const double y = image(rng);
    const double Z = depth(rng);
    Matrix26d expected;
    expected << -1 / Z, 0, x / Z, x * y, -(1 + x * x), y,  //
        0, -1 / Z, y / Z, 1 + y * y, -x * y, -x;
    EXPECT_LT((pointInteractionMatrix(x, y, Z) - expected).norm(), 1e-12) << "trial " << trial;
  }
}

// L_θu = I - θ/2 [u]x + (1 - sinc θ / sinc²(θ/2)) [u]x² (Chaumette & Hutchinson 2006, §4),
// u a unit axis, at random angles up to just below π.
TEST(ThetaUInteractionMatrix, EqualsTheClosedFormAtRandomAngles) {
  std::mt19937 rng(52);
  std::uniform_real_distribution<double> angle(0.01, 3.1);
  const auto sinc = [](double a) { return std::sin(a) / a; };
  for (int trial = 0; trial < 50; ++trial) {
    const double theta = angle(rng);
    const Eigen::Vector3d u = gaussian3(rng).normalized();
    const Eigen::Matrix3d ux = model::skew(u);
    const Eigen::Matrix3d expected = Eigen::Matrix3d::Identity() - theta / 2.0 * ux +
                                     (1.0 - sinc(theta) / std::pow(sinc(theta / 2.0), 2)) * ux * ux;
    EXPECT_LT((thetaUInteractionMatrix(theta * u) - expected).norm(), 1e-10) << "theta " << theta;
  }
}

TEST(PointInteractionMatrix, PredictsTheImageVelocityOfAStaticPoint) {
  std::mt19937 rng(41);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d P0(0.3 * gaussian3(rng).x(), 0.3 * gaussian3(rng).y(),
                             1.0 + std::abs(gaussian3(rng).z()));
    model::Vector6d twist;
    twist << gaussian3(rng), gaussian3(rng);
    const auto image = [&](double t) {
      const Eigen::Vector3d P = pointInCamera(P0, twist, t);
      return Eigen::Vector2d(P.x() / P.z(), P.y() / P.z());
    };
    const Eigen::Vector2d expected = (image(kStep) - image(-kStep)) / (2 * kStep);
    const Eigen::Vector2d actual =
        pointInteractionMatrix(P0.x() / P0.z(), P0.y() / P0.z(), P0.z()) * twist;
    EXPECT_LT((actual - expected).norm(), 1e-5 * (1.0 + expected.norm())) << "trial " << trial;
  }
}

TEST(PointInteractionMatrix, RateMatchesFiniteDifferences) {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d s0 = gaussian3(rng);
    const Eigen::Vector3d s_dot = gaussian3(rng);
    const double Z0 = 1.0 + std::abs(s0.z());
    const auto L_at = [&](double t) {
      return pointInteractionMatrix(s0.x() + t * s_dot.x(), s0.y() + t * s_dot.y(),
                                    Z0 + t * s_dot.z());
    };
    const Matrix26d expected = (L_at(kStep) - L_at(-kStep)) / (2 * kStep);
    const Matrix26d actual =
        pointInteractionMatrixRate(s0.x(), s0.y(), Z0, s_dot.x(), s_dot.y(), s_dot.z());
    EXPECT_LT((actual - expected).norm(), kTolerance * (1.0 + expected.norm()));
  }
}

// d(θu)/dt by finite differences for R(t) = exp(t [ω]x) R0.
Eigen::Vector3d thetaURateByDifferences(const Eigen::Matrix3d& R0, const Eigen::Vector3d& omega) {
  return (thetaU(expSO3(kStep * omega) * R0) - thetaU(expSO3(-kStep * omega) * R0)) / (2 * kStep);
}

void expectThetaUMatrixMatches(double angle, std::uint32_t seed) {
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 30; ++trial) {
    const Eigen::Matrix3d R0 = expSO3(angle * gaussian3(rng).normalized());
    const Eigen::Vector3d omega = gaussian3(rng);
    const Eigen::Vector3d expected = thetaURateByDifferences(R0, omega);
    const Eigen::Vector3d actual = thetaUInteractionMatrix(thetaU(R0)) * omega;
    EXPECT_LT((actual - expected).norm(), 1e-5 * (1.0 + expected.norm()))
        << "angle " << angle << " trial " << trial;
  }
}

TEST(ThetaUInteractionMatrix, MatchesFiniteDifferencesAtRandomAngles) {
  expectThetaUMatrixMatches(0.7, 43);
  expectThetaUMatrixMatches(2.0, 44);
}

TEST(ThetaUInteractionMatrix, MatchesFiniteDifferencesNearZero) {
  // Below 1e-5 rad the finite differences cross θ = 0, where θu is smooth.
  expectThetaUMatrixMatches(1e-3, 45);
  expectThetaUMatrixMatches(1e-7, 46);
  EXPECT_TRUE(thetaUInteractionMatrix(Eigen::Vector3d::Zero()).isIdentity());
}

TEST(ThetaUInteractionMatrix, MatchesFiniteDifferencesNearPi) {
  // θu is discontinuous at π itself; 3.1 rad leaves room for the difference steps.
  expectThetaUMatrixMatches(3.1, 47);
}

TEST(ThetaUInteractionMatrix, RateMatchesFiniteDifferences) {
  std::mt19937 rng(48);
  for (double angle : {1e-4, 0.005, 0.02, 1.0, 3.0}) {
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::Vector3d r = angle * gaussian3(rng).normalized();
      const Eigen::Vector3d r_dot = gaussian3(rng);
      const Eigen::Matrix3d expected = (thetaUInteractionMatrix(r + kStep * r_dot) -
                                        thetaUInteractionMatrix(r - kStep * r_dot)) /
                                       (2 * kStep);
      const Eigen::Matrix3d actual = thetaUInteractionMatrixRate(r, r_dot);
      EXPECT_LT((actual - expected).norm(), kTolerance * (1.0 + expected.norm()))
          << "angle " << angle << " trial " << trial;
    }
  }
}

TEST(PinholeCamera, FieldOfViewSpansTheImageWidth) {
  const PinholeCamera camera = PinholeCamera::fromFieldOfView(640, 480, 1.0);
  const double edge = std::tan(0.5);  // normalised x of a ray at half the field of view
  EXPECT_NEAR(camera.toPixel({edge, 0.0}).x(), 639.5, 1e-9);  // the last pixel's outer edge
  EXPECT_NEAR(camera.toPixel({edge, 0.0}).x() - camera.toPixel({-edge, 0.0}).x(), 640.0, 1e-9);
  EXPECT_NEAR(camera.cx, 319.5, 1e-12);
  EXPECT_NEAR(camera.cy, 239.5, 1e-12);
  const Eigen::Vector2d pixel(100.25, 400.75);
  EXPECT_LT((camera.toPixel(camera.toNormalised(pixel)) - pixel).norm(), 1e-12);
  EXPECT_TRUE(camera.inImage({0.0, 0.0}));
  EXPECT_FALSE(camera.inImage({-1.0, 10.0}));
}

}  // namespace
}  // namespace servowalk::vision
