#pragma once

#include "servowalk/model/data.hpp"

namespace servowalk::model {

// Centre of mass of the whole robot from the state set by forwardKinematics: sets
// data.p_world_com, data.v_world_com, data.Jdot_qdot_com, data.J_com and the subtree masses
// and centres of mass. Column k of J_com is the velocity of the CoM of the subtree moved by
// dof k, weighted by that subtree's share of the total mass.
void centerOfMass(const Model& model, Data& data);

}  // namespace servowalk::model
