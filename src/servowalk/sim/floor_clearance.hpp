#pragma once

#include "servowalk/sim/simulation.hpp"

namespace servowalk::sim {

// Whether floorClearance handles MuJoCo geom `geom`'s shape: sphere, capsule, cylinder, box,
// mesh.
[[nodiscard]] bool hasFloorClearance(const Simulation& simulation, int geom);

// Signed distance (m) from MuJoCo geom `geom` to the plane geom `plane`, at the poses of the
// last mj_forward or mj_step: the plane's normal n (its frame's z) dotted with the geom's
// centre less the plane's origin, minus the geom's support along n (for a box of half-sizes h
// and axes r_i, Σ h_i |n·r_i|; for a mesh, its lowest vertex's). Positive above the plane, negative
// when penetrating: MuJoCo's contact distance for the pair. Needs hasFloorClearance;
// allocation-free.
[[nodiscard]] double floorClearance(const Simulation& simulation, int plane, int geom);

}  // namespace servowalk::sim
