#pragma once

#include <Eigen/Core>

namespace servowalk::sim {

// The one place where MuJoCo's free-flyer state layout meets ours (docs/conventions.md, "Free
// flyer").
// Ours:   q = [p_world_base; quat_world_base (x, y, z, w); joints],
//         v = [v_base (base axes); w_base (base axes); joint rates].
// MuJoCo: qpos = [p_world_base; quat_world_base (w, x, y, z); joints],
//         qvel = [ṗ_world_base (world axes); w_base (base axes); joint rates].
// Joints are in the same order (the generated scene keeps our body order); here MuJoCo's arrays
// hold the robot's dofs only (Simulation gathers them, leaving out mimic joints). Sizes: nq, nv.

// (q, v) to (qpos, qvel).
void toMujocoState(const Eigen::Ref<const Eigen::VectorXd>& q,
                   const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> qpos,
                   Eigen::Ref<Eigen::VectorXd> qvel);

// (qpos, qvel) to (q, v); the quaternion is normalised.
void fromMujocoState(const Eigen::Ref<const Eigen::VectorXd>& qpos,
                     const Eigen::Ref<const Eigen::VectorXd>& qvel, Eigen::Ref<Eigen::VectorXd> q,
                     Eigen::Ref<Eigen::VectorXd> v);

// T (nv x nv) such that qvel = T(q) v: identity but for R_world_base in the top-left block.
// Then J_ours = J_mujoco T, M_ours = Tᵀ M_mujoco T and forces map as f_ours = Tᵀ f_mujoco.
void mujocoVelocityMap(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::MatrixXd> T);

}  // namespace servowalk::sim
