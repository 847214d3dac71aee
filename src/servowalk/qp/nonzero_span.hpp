#pragma once

#include <Eigen/Core>
#include <vector>

#include "servowalk/qp/problem.hpp"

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
// Makes spans[i] (one per row of M, whose column count is a multiple of kPaddedRows) hold
// row i: kept while the row is zero outside it, found again otherwise, so that a matrix
// refilled with the same pattern (a controller's tick after tick) costs one look at the
// packets outside each span. True if any span was found again.
bool refreshNonzeroSpans(const RowMajorMatrix& M, std::vector<NonzeroSpan>& spans);

}  // namespace servowalk::qp
