#include "servowalk/qp/row_scan.hpp"

#include <algorithm>
#include <cmath>

namespace servowalk::qp {

RowScan scanRows(const RowMajorMatrix& M, RowMajorMatrix* padded,
                 Eigen::Ref<Eigen::VectorXd> squared_norm, std::vector<NonzeroSpan>& spans) {
  RowScan scan;
  // 0·v is ±0 for every finite v and NaN for ±∞ and NaN: one vectorised sum tells them apart,
  // where Eigen's allFinite() tests entry by entry.
  scan.finite = !std::isnan((M.array() * 0.0).sum());
  if (!scan.finite) {
    return scan;
  }
  if (padded != nullptr) {
    padded->leftCols(M.cols()) = M;
  }
  squared_norm = M.rowwise().squaredNorm();
  const auto columns = static_cast<int>(M.cols());
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    const auto row = M.row(i);
    NonzeroSpan& span = spans[i];
    const int end = std::min(span.end, columns);
    if (row.head(span.begin).cwiseAbs().sum() != 0.0 ||
        row.tail(columns - end).cwiseAbs().sum() != 0.0) {
      span = alignedNonzeroSpan(row);
      scan.spans_changed = true;
    }
  }
  return scan;
}

}  // namespace servowalk::qp
