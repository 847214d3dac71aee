#include "servowalk/sim/floor_clearance.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace servowalk::sim {

namespace {

using RowMajor3d = Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>;

// The geom's extent from its centre along the unit direction −a, a's components in the
// geom's axes: max over the shape's points x of −a·x (the vertices' for a mesh, whose MuJoCo
// convex hull they span).
double support(const mjModel* m, int geom, const Eigen::Vector3d& a) {
  const mjtNum* size = m->geom_size + 3 * static_cast<std::ptrdiff_t>(geom);
  switch (m->geom_type[geom]) {
    case mjGEOM_MESH: {
      const int mesh = m->geom_dataid[geom];
      const float* vertices = m->mesh_vert + 3 * static_cast<std::ptrdiff_t>(m->mesh_vertadr[mesh]);
      double extent = -std::numeric_limits<double>::infinity();
      for (int v = 0; v < m->mesh_vertnum[mesh]; ++v) {
        const float* x = vertices + 3 * static_cast<std::ptrdiff_t>(v);
        extent = std::max(extent, -(a.x() * x[0] + a.y() * x[1] + a.z() * x[2]));
      }
      return extent;
    }
    case mjGEOM_SPHERE:
      return size[0];
    case mjGEOM_CAPSULE:  // radius, half-length along z
      return size[0] + size[1] * std::abs(a.z());
    case mjGEOM_CYLINDER:  // radius, half-height: the rim's point farthest along a
      return size[1] * std::abs(a.z()) + size[0] * std::sqrt(std::max(0.0, 1.0 - a.z() * a.z()));
    default:  // mjGEOM_BOX, half-sizes
      return size[0] * std::abs(a.x()) + size[1] * std::abs(a.y()) + size[2] * std::abs(a.z());
  }
}

}  // namespace

bool hasFloorClearance(const Simulation& simulation, int geom) {
  const int type = simulation.mujocoModel()->geom_type[geom];
  return type == mjGEOM_SPHERE || type == mjGEOM_CAPSULE || type == mjGEOM_CYLINDER ||
         type == mjGEOM_BOX || type == mjGEOM_MESH;
}

double floorClearance(const Simulation& simulation, int plane, int geom) {
  const mjModel* m = simulation.mujocoModel();
  const mjData* d = simulation.mujocoData();
  const auto p = static_cast<std::ptrdiff_t>(plane);
  const auto g = static_cast<std::ptrdiff_t>(geom);
  const Eigen::Map<const RowMajor3d> R_world_plane(d->geom_xmat + 9 * p);
  const Eigen::Map<const RowMajor3d> R_world_geom(d->geom_xmat + 9 * g);
  const Eigen::Vector3d n_world = R_world_plane.col(2);
  const Eigen::Vector3d p_plane_geom = Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * g) -
                                       Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * p);
  const Eigen::Vector3d n_geom = R_world_geom.transpose() * n_world;
  return n_world.dot(p_plane_geom) - support(m, geom, n_geom);
}

}  // namespace servowalk::sim
