#include "servowalk/sim/support_polygon.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace servowalk::sim {

namespace {

// z of (b - a) x (c - a): positive when a, b, c turn counter-clockwise.
double turn(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d ab = b - a;
  const Eigen::Vector2d ac = c - a;
  return ab.x() * ac.y() - ab.y() * ac.x();
}

double distanceToSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                         const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

bool lexicographicallyLess(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
}

}  // namespace

void SupportPolygon::addSole(const model::SE3& X_world_sole, double length, double width) {
  if (size_ + 4 > kMaxPoints) {
    throw std::length_error("SupportPolygon: more than two soles");
  }
  for (const double sx : {-0.5, 0.5}) {
    for (const double sy : {-0.5, 0.5}) {
      points_[size_++] =
          X_world_sole.actPoint(Eigen::Vector3d(sx * length, sy * width, 0.0)).head<2>();
    }
  }
}

void SupportPolygon::build() {
  const int n = std::clamp(size_, 0, kMaxPoints);  // tells the optimiser the bounds
  // Insertion sort by (x, y): n <= 8, and GCC 12 reports false array-bounds warnings on
  // std::sort over a fixed array.
  std::array<Eigen::Vector2d, kMaxPoints> sorted = points_;
  for (int i = 1; i < n; ++i) {
    for (int k = i; k > 0 && lexicographicallyLess(sorted[k], sorted[k - 1]); --k) {
      std::swap(sorted[k], sorted[k - 1]);
    }
  }
  std::array<Eigen::Vector2d, 2 * static_cast<std::size_t>(kMaxPoints)> hull;
  int count = 0;
  // Lower hull left to right, then upper hull right to left.
  for (int pass = 0; pass < 2; ++pass) {
    const int start = count;
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d& p = sorted[pass == 0 ? k : n - 1 - k];
      while (count >= start + 2 && turn(hull[count - 2], hull[count - 1], p) <= 0.0) {
        --count;
      }
      hull[count++] = p;
    }
    --count;  // the last point starts the other chain
  }
  size_ = std::clamp(count, 1, kMaxPoints);
  std::copy(hull.begin(), hull.begin() + size_, points_.begin());
}

double SupportPolygon::signedDistance(const Eigen::Vector2d& p_world) const {
  if (size_ == 0) {
    throw std::logic_error("SupportPolygon: no sole");
  }
  double boundary = std::numeric_limits<double>::infinity();
  bool inside = size_ >= 3;
  for (int k = 0; k < size_; ++k) {
    const Eigen::Vector2d& a = points_[k];
    const Eigen::Vector2d& b = points_[(k + 1) % size_];
    boundary = std::min(boundary, distanceToSegment(a, b, p_world));
    inside = inside && turn(a, b, p_world) >= 0.0;
  }
  return inside ? boundary : -boundary;
}

}  // namespace servowalk::sim
