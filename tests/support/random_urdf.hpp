#pragma once

#include <cstdint>
#include <string>

namespace servowalk::testing {

// URDF text of a random kinematic tree with `links` links: revolute, continuous, prismatic and
// fixed joints with random origins and non-aligned axes, random valid inertias (from solid
// boxes), massless and massive fixed links. An independent input for the dynamics tests. With
// `mimic`, about a third of the moving joints are <mimic> joints of an earlier moving joint (a
// mimic of a mimic included) with random multipliers and offsets.
[[nodiscard]] std::string randomTreeUrdf(std::uint32_t seed, int links, bool mimic = false);

}  // namespace servowalk::testing
