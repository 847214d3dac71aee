#pragma once

#include <Eigen/Core>
#include <array>

#include "servowalk/model/se3.hpp"

namespace servowalk::sim {

// The convex hull of the soles in contact, in the floor plane (world x, y, m), counter-clockwise.
// Fixed capacity (two rectangular soles), so building one never allocates.
class SupportPolygon {
 public:
  static constexpr int kMaxPoints = 8;

  // Adds the four corners of a sole rectangle (length along the sole frame's x, width along its
  // y, m) centred on X_world_sole; at most two soles.
  void addSole(const model::SE3& X_world_sole, double length, double width);
  // Replaces the added corners by their convex hull (Andrew's monotone chain).
  void build();

  [[nodiscard]] bool empty() const { return size_ == 0; }
  // Signed distance (m) from p_world to the boundary: positive inside, negative outside.
  // Needs build() and at least one sole.
  [[nodiscard]] double signedDistance(const Eigen::Vector2d& p_world) const;

 private:
  std::array<Eigen::Vector2d, kMaxPoints> points_;
  int size_ = 0;
};

}  // namespace servowalk::sim
