#include "servowalk/wbc/contact_surface.hpp"

namespace servowalk::wbc {

ContactSurface::ContactSurface(int frame, double length, double width, double friction)
    : frame_(frame), friction_(friction) {
  const double x = length / 2;
  const double y = width / 2;
  corners_ << x, x, -x, -x, y, -y, -y, y, 0, 0, 0, 0;
  const double mu = friction;
  directions_ << mu, -mu, 0, 0, 0, 0, mu, -mu, 1, 1, 1, 1;
  directions_.colwise().normalize();
}

void ContactSurface::generators(const model::SE3& X_world_frame, GeneratorMatrix& G) const {
  for (int c = 0; c < 4; ++c) {
    const Eigen::Vector3d r = X_world_frame.R * corners_.col(c);
    for (int d = 0; d < 4; ++d) {
      const Eigen::Vector3d f = X_world_frame.R * directions_.col(d);
      G.col(4 * c + d) << f, r.cross(f);
    }
  }
}

}  // namespace servowalk::wbc
