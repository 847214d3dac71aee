#pragma once

#include "servowalk/model/data.hpp"

namespace servowalk::model {

// Which axes and origin a frame's velocity, Jacobian or acceleration is expressed in.
enum class Reference {
  kLocal,              // the frame's own axes, at its origin: (v, w) as a camera sees them
  kLocalWorldAligned,  // world axes at the frame's origin: (ṗ_world_frame, w_world)
};

// All functions below read the kinematic state set by forwardKinematics(model, data, q, v).

// X_world_frame.
[[nodiscard]] SE3 framePlacement(const Model& model, const Data& data, int frame);

// The frame's spatial velocity [linear; angular] (m/s, rad/s) in `reference`.
[[nodiscard]] Vector6d frameVelocity(const Model& model, const Data& data, int frame,
                                     Reference reference);

// The 6 x nv frame Jacobian in `reference`: frameVelocity = J v. Columns of joints that do not
// move the frame are set to zero.
void frameJacobian(const Model& model, const Data& data, int frame, Reference reference,
                   Eigen::Ref<Eigen::MatrixXd> J);

// J̇ v for the frame in `reference`, i.e. d/dt (J v) - J v̇ = d/dt(frameVelocity) at v̇ = 0.
// In kLocal this is the body-frame spatial acceleration; in kLocalWorldAligned the classical
// acceleration (p̈_world_frame, ẇ_world). Needs forwardKinematics with q̈ = 0.
[[nodiscard]] Vector6d frameJdotQdot(const Model& model, const Data& data, int frame,
                                     Reference reference);

}  // namespace servowalk::model
