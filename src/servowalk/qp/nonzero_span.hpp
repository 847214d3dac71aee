#pragma once

#include <Eigen/Core>

namespace servowalk::qp {

// Entries [begin, end) of a vector, both multiples of kPaddedRows (padding.hpp), outside which
// it is zero: the rows of the factors that a product with it must read.
struct NonzeroSpan {
  int begin = 0;
  int end = 0;
};

// The span of v's nonzero entries, widened to whole packets; {0, 0} when v is zero.
[[nodiscard]] NonzeroSpan alignedNonzeroSpan(const Eigen::Ref<const Eigen::RowVectorXd>& v);
// The index after v's last nonzero entry, looked for down to `floor` only (floor if none lies
// past it).
[[nodiscard]] int nonzeroEnd(const Eigen::Ref<const Eigen::VectorXd>& v, int floor);

}  // namespace servowalk::qp
