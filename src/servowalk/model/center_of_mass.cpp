#include "servowalk/model/center_of_mass.hpp"

namespace servowalk::model {

void centerOfMass(const Model& model, Data& data) {
  Eigen::Vector3d mv_total = Eigen::Vector3d::Zero();
  Eigen::Vector3d ma_total = Eigen::Vector3d::Zero();
  for (int i = 0; i < model.nbodies; ++i) {
    const Inertia& inertia = model.inertias[i];
    const Eigen::Vector3d c = data.oMi[i].actPoint(inertia.com);
    const Vector6d& v = data.ov[i];
    const Vector6d& a = data.oa[i];
    const Eigen::Vector3d v_c = v.head<3>() + v.tail<3>().cross(c);
    const Eigen::Vector3d a_c = a.head<3>() + a.tail<3>().cross(c) + v.tail<3>().cross(v_c);
    data.subtree_mass[i] = inertia.mass;
    data.subtree_com[i] = inertia.mass * c;
    mv_total += inertia.mass * v_c;
    ma_total += inertia.mass * a_c;
  }
  for (int i = model.nbodies - 1; i > 0; --i) {
    data.subtree_mass[model.parents[i]] += data.subtree_mass[i];
    data.subtree_com[model.parents[i]] += data.subtree_com[i];
  }
  const double mass = data.subtree_mass[0];
  for (int i = 0; i < model.nbodies; ++i) {
    data.subtree_com[i] /= data.subtree_mass[i];
  }
  data.p_world_com = data.subtree_com[0];
  data.v_world_com = mv_total / mass;
  data.Jdot_qdot_com = ma_total / mass;
  // Column of dof k: the velocity of its subtree's CoM, times the subtree's mass fraction (summed
  // over the bodies a mimic joint moves with it).
  data.J_com.setZero();
  for (int i = 1; i < model.nbodies; ++i) {
    const Vector6d& S = data.S[i];
    data.J_com.col(model.idx_v[i]) +=
        (data.subtree_mass[i] / mass) * (S.head<3>() + S.tail<3>().cross(data.subtree_com[i]));
  }
  for (int k = 0; k < 6; ++k) {
    const auto S = data.J_base.col(k);
    data.J_com.col(k) = S.head<3>() + S.tail<3>().cross(data.p_world_com);
  }
}

}  // namespace servowalk::model
