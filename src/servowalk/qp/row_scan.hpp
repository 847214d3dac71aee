#pragma once

#include <Eigen/Core>
#include <vector>

#include "servowalk/qp/nonzero_span.hpp"
#include "servowalk/qp/problem.hpp"

namespace servowalk::qp {

// What scanRows found.
struct RowScan {
  bool finite = true;          // every entry of the rows is finite
  bool spans_changed = false;  // some span was found again
};

// The solver's one pass over C's rows in every solve, packet by packet, each row in turn:
// - copies it into `padded` when that is not null (C's rows followed by zeros to a multiple
//   of kPaddedRows columns, padding.hpp, which the copy leaves as they are); otherwise M's
//   column count must be such a multiple, and M is read in place;
// - checks that its entries are finite (0·v is 0 for every finite v and NaN otherwise);
// - keeps spans[i] while row i is zero outside it and finds it again otherwise, so that a
//   matrix refilled with the same pattern (a controller's tick after tick) keeps its spans
//   and costs one look at the packets outside each;
// - writes ‖row i‖² into squared_norm(i), summed over the span only.
// One pass rather than three (the check, the copy and the scan) reads C once from wherever
// it is in the caches. Allocation-free.
RowScan scanRows(const RowMajorMatrix& M, RowMajorMatrix* padded,
                 Eigen::Ref<Eigen::VectorXd> squared_norm, std::vector<NonzeroSpan>& spans);

}  // namespace servowalk::qp
