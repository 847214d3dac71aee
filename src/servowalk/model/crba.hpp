#pragma once

#include "servowalk/model/data.hpp"

namespace servowalk::model {

// Composite rigid-body algorithm (Featherstone 2008, §6.2, in world coordinates): sets data.M,
// the full symmetric joint-space inertia matrix, plus model.armature on its diagonal, and
// data.oYcrb. Reads the state set by forwardKinematics.
void crba(const Model& model, Data& data);

}  // namespace servowalk::model
