#include "servowalk/model/crba.hpp"

namespace servowalk::model {

void crba(const Model& model, Data& data) {
  for (int i = 0; i < model.nbodies; ++i) {
    data.oYcrb[i] = data.oYi[i];
  }
  for (int i = model.nbodies - 1; i > 0; --i) {
    data.oYcrb[model.parents[i]] += data.oYcrb[i];
  }
  // S_jᵀ Ycrb_k S_k for every body j that supports body k (Featherstone 2008, eq. 6.5), added
  // into the entries of their dofs: a mimic joint's terms join its leader's (M = Gᵀ M_tree G,
  // G the map from the dofs to the tree's joint rates).
  data.M.setZero();
  for (int i = model.nbodies - 1; i > 0; --i) {
    const int iv = model.idx_v[i];
    const Vector6d F = data.oYcrb[i] * data.S[i];
    data.M(iv, iv) += data.S[i].dot(F);
    for (int body = model.parents[i]; body > 0; body = model.parents[body]) {
      const int jv = model.idx_v[body];
      const double m = data.S[body].dot(F);
      data.M(jv, iv) += m;
      data.M(iv, jv) += m;
    }
    const Vector6d base_row = data.J_base.transpose() * F;
    data.M.block<6, 1>(0, iv) += base_row;
    data.M.block<1, 6>(iv, 0) += base_row.transpose();
  }
  data.M.topLeftCorner<6, 6>().noalias() = data.J_base.transpose() * data.oYcrb[0] * data.J_base;
  data.M.diagonal() += model.armature;
}

}  // namespace servowalk::model
