#pragma once

#include <string>

#include "servowalk/model/model.hpp"

namespace servowalk::model {

// Builds a Model from a URDF file with a free-flyer root at the URDF's root link. Fixed joints
// are fused (their child's inertia joins the parent body, its link becomes a Frame). Throws
// config::LoadError naming the file and the element for: a file that does not parse, a moving
// or root link without <inertial>, a mass <= 0, an inertia that is not physically valid, a joint
// type other than revolute, continuous, prismatic or fixed, a mimic joint, a zero axis, missing
// velocity or effort limits, and mesh geometry.
[[nodiscard]] Model loadUrdf(const std::string& path);

// The same from URDF text; `file` names it in errors.
[[nodiscard]] Model parseUrdf(const std::string& xml, const std::string& file);

}  // namespace servowalk::model
