#pragma once

#include <cstdint>
#include <string>

namespace servowalk::testing {

// URDF text of a random kinematic tree with `links` links: revolute, continuous, prismatic and
// fixed joints with random origins and non-aligned axes, random valid inertias (from solid
// boxes), massless and massive fixed links. An independent input for the dynamics tests.
[[nodiscard]] std::string randomTreeUrdf(std::uint32_t seed, int links);

}  // namespace servowalk::testing
