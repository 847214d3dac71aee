#include "servowalk/model/crba.hpp"

namespace servowalk::model {

void crba(const Model& model, Data& data) {
  for (int i = 0; i < model.nbodies; ++i) {
    data.oYcrb[i] = data.oYi[i];
  }
  for (int i = model.nbodies - 1; i > 0; --i) {
    data.oYcrb[model.parents[i]] += data.oYcrb[i];
  }
  // M(j, k) = S_jᵀ Ycrb_k S_k for every dof j that supports body k (Featherstone 2008, eq. 6.5).
  for (int i = model.nbodies - 1; i > 0; --i) {
    const int iv = model.idx_v[i];
    const Vector6d F = data.oYcrb[i] * data.J.col(iv);
    for (int body = i; body > 0; body = model.parents[body]) {
      const int jv = model.idx_v[body];
      const double m = data.J.col(jv).dot(F);
      data.M(jv, iv) = m;
      data.M(iv, jv) = m;
    }
    const Vector6d base_row = data.J.leftCols<6>().transpose() * F;
    data.M.block<6, 1>(0, iv) = base_row;
    data.M.block<1, 6>(iv, 0) = base_row.transpose();
  }
  const auto J_base = data.J.leftCols<6>();
  data.M.topLeftCorner<6, 6>().noalias() = J_base.transpose() * data.oYcrb[0] * J_base;
  data.M.diagonal() += model.armature;
}

}  // namespace servowalk::model
