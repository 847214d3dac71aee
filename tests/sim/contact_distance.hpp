#pragma once

#include <mujoco/mujoco.h>

#include <algorithm>
#include <limits>

namespace servowalk::testing {

// The smallest signed distance (m) among MuJoCo's contacts of the last mj_forward: the oracle
// of floorClearance for a geom with a margin large enough that MuJoCo reports its contact.
inline double nearestContactDistance(const mjData* d) {
  double nearest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < d->ncon; ++i) {
    nearest = std::min(nearest, d->contact[i].dist);
  }
  return nearest;
}

}  // namespace servowalk::testing
