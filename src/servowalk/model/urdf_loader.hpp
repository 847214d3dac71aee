#pragma once

#include <map>
#include <string>

#include "servowalk/config/load_error.hpp"
#include "servowalk/model/mesh_path.hpp"
#include "servowalk/model/model.hpp"

namespace servowalk::model {

// Joints held at a value (rad, or m for a prismatic joint), by URDF joint name: they are fused
// like fixed joints, their child at that value, and are no degree of freedom of the Model.
using LockedJoints = std::map<std::string, double>;

// The LoadError for a locked joint the URDF has no moving joint of: `joint()` names it, so that
// the file that locks it can name its own key.
class UnknownLockedJoint : public config::LoadError {
 public:
  UnknownLockedJoint(const std::string& file, std::string joint);
  [[nodiscard]] const std::string& joint() const { return joint_; }

 private:
  std::string joint_;
};

// Builds a Model from a URDF file with a free-flyer root at the URDF's root link. Fixed (and
// locked) joints are fused: their child's inertia joins the parent body, its link becomes a
// Frame; a massless link takes the mass fixed to it. A <mimic> joint follows its leader (through
// chains of mimics) and is no degree of freedom; it is locked with its leader, and its <limit>
// narrows the leader's. Throws config::LoadError naming the file and the element for: a file
// that does not parse, a moving link with no mass on it or fixed to it, a negative mass, an
// inertia that is not physically valid, a joint type other than revolute, continuous, prismatic
// or fixed, a mimic of a missing or fixed joint, a zero multiplier or a mimic cycle, a zero axis,
// an actuated joint without velocity or effort limits, a mesh file that is not found
// (resolveMeshPath, with `packages` and the environment's ROS_PACKAGE_PATH), and a locked joint the
// URDF does not have (UnknownLockedJoint). Mesh files are found here and read when used (the scene,
// the sole check).
[[nodiscard]] Model loadUrdf(const std::string& path, const LockedJoints& locked = {},
                             const PackagePaths& packages = {});

// The same from URDF text; `file` names it in errors, its directory anchors relative meshes.
[[nodiscard]] Model parseUrdf(const std::string& xml, const std::string& file,
                              const LockedJoints& locked = {}, const PackagePaths& packages = {});

}  // namespace servowalk::model
