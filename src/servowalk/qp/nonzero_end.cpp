#include "servowalk/qp/nonzero_end.hpp"

#include "servowalk/qp/padding.hpp"

namespace servowalk::qp {

int nonzeroEnd(const Eigen::Ref<const Eigen::VectorXd>& v, int floor) {
  // Whole packets of zeros first (a row over a leading block has a long zero tail).
  auto end = static_cast<int>(v.size());
  while (end - kPaddedRows >= floor &&
         v.segment<kPaddedRows>(end - kPaddedRows).cwiseAbs().maxCoeff() == 0.0) {
    end -= kPaddedRows;
  }
  while (end > floor && v(end - 1) == 0.0) {
    --end;
  }
  return end;
}

}  // namespace servowalk::qp
