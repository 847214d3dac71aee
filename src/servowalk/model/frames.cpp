#include "servowalk/model/frames.hpp"

namespace servowalk::model {

namespace {

// A world Plücker motion (taken at the world origin) re-expressed in `reference` for a frame
// at X_world_frame.
Vector6d expressMotion(const SE3& X_world_frame, const Vector6d& o_motion, Reference reference) {
  if (reference == Reference::kLocal) {
    return X_world_frame.actInvMotion(o_motion);
  }
  Vector6d out;
  out.head<3>() = o_motion.head<3>() + o_motion.tail<3>().cross(X_world_frame.p);
  out.tail<3>() = o_motion.tail<3>();
  return out;
}

}  // namespace

SE3 framePlacement(const Model& model, const Data& data, int frame) {
  const Frame& f = model.frames[frame];
  return data.oMi[f.body] * f.X_body_frame;
}

Vector6d frameVelocity(const Model& model, const Data& data, int frame, Reference reference) {
  return expressMotion(framePlacement(model, data, frame), data.ov[model.frames[frame].body],
                       reference);
}

void frameJacobian(const Model& model, const Data& data, int frame, Reference reference,
                   Eigen::Ref<Eigen::MatrixXd> J) {
  const SE3 X_world_frame = framePlacement(model, data, frame);
  J.setZero();
  for (int body = model.frames[frame].body; body > 0; body = model.parents[body]) {
    J.col(model.idx_v[body]) += expressMotion(X_world_frame, data.S[body], reference);
  }
  for (int k = 0; k < 6; ++k) {
    J.col(k) = expressMotion(X_world_frame, data.J_base.col(k), reference);
  }
}

Vector6d frameJdotQdot(const Model& model, const Data& data, int frame, Reference reference) {
  const SE3 X_world_frame = framePlacement(model, data, frame);
  const int body = model.frames[frame].body;
  const Vector6d& a = data.oa[body];
  if (reference == Reference::kLocal) {
    // d/dt (X⁻¹ · ov) = X⁻¹ · oa - X⁻¹ · (ov x ov) = X⁻¹ · oa.
    return X_world_frame.actInvMotion(a);
  }
  // Classical acceleration of the point p: a_o + α x p + ω x (v_o + ω x p).
  const Vector6d& v = data.ov[body];
  const Eigen::Vector3d& p = X_world_frame.p;
  const Eigen::Vector3d v_point = v.head<3>() + v.tail<3>().cross(p);
  Vector6d out;
  out.head<3>() = a.head<3>() + a.tail<3>().cross(p) + v.tail<3>().cross(v_point);
  out.tail<3>() = a.tail<3>();
  return out;
}

}  // namespace servowalk::model
