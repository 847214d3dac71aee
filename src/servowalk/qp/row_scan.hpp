#pragma once

#include <Eigen/Core>
#include <vector>

#include "servowalk/qp/nonzero_span.hpp"
#include "servowalk/qp/problem.hpp"

namespace servowalk::qp {

// The solver's look at C's rows in every solve, on M = C with its rows padded by zeros to a
// multiple of kPaddedRows columns (padding.hpp), packet by packet:
// - keeps spans[i] while row i is zero outside it and finds it again otherwise, so that a
//   matrix refilled with the same pattern (a controller's tick after tick) keeps its spans
//   and costs one look at the packets outside each;
// - writes ‖row i‖² into squared_norm(i), summed over the span only.
// True if any span was found again. Allocation-free.
bool scanRows(const RowMajorMatrix& M, Eigen::Ref<Eigen::VectorXd> squared_norm,
              std::vector<NonzeroSpan>& spans);

}  // namespace servowalk::qp
