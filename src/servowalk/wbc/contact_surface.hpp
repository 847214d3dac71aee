#pragma once

#include "servowalk/model/data.hpp"

namespace servowalk::wbc {

// A rectangular contact surface on a robot frame (a sole): 4 corners x 4 generators of the
// linearised friction cone (the pyramid inscribed in the cone of coefficient mu, Vaillant et
// al. 2016, §3). The contact wrench on the robot, at the frame origin in world axes
// [f; τ], is G λ with λ >= 0 the 16 generator weights (N).
class ContactSurface {
 public:
  static constexpr int kGenerators = 16;
  using GeneratorMatrix = Eigen::Matrix<double, 6, kGenerators>;

  // `length` along the frame's x and `width` along its y (m); the surface normal is its z.
  ContactSurface(int frame, double length, double width, double friction);

  [[nodiscard]] int frame() const { return frame_; }
  [[nodiscard]] double friction() const { return friction_; }

  // G for the frame at X_world_frame.
  void generators(const model::SE3& X_world_frame, GeneratorMatrix& G) const;
  // Corners in the frame (m), columns.
  [[nodiscard]] const Eigen::Matrix<double, 3, 4>& corners() const { return corners_; }
  // The sole's extent along the frame's x and y (m).
  [[nodiscard]] double length() const { return 2.0 * corners_(0, 0); }
  [[nodiscard]] double width() const { return 2.0 * corners_(1, 0); }

 private:
  int frame_;
  double friction_;
  Eigen::Matrix<double, 3, 4> corners_;
  Eigen::Matrix<double, 3, 4> directions_;  // unit generator directions in the frame
};

}  // namespace servowalk::wbc
