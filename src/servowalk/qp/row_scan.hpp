#pragma once

#include <Eigen/Core>
#include <vector>

#include "servowalk/qp/nonzero_span.hpp"
#include "servowalk/qp/problem.hpp"

namespace servowalk::qp {

// What scanRows found.
struct RowScan {
  bool finite = true;          // every entry of the rows is finite
  bool spans_changed = false;  // some span was found again and differs
};

// The solver's one pass over C's rows in every solve, packet by packet, each row in turn:
// - copies it into `padded` when that is not null (C's rows followed by zeros to a multiple
//   of kPaddedRows columns, padding.hpp, which the copy keeps); otherwise M's
//   column count must be such a multiple, and M is read in place;
// - checks that its entries are finite (0·v is 0 for every finite v and NaN otherwise);
// - sums the squares of its entries in spans[i] into squared_norm(i), and or-s the bits of
//   the others.
// A matrix refilled with the same pattern (a controller's tick after tick) keeps its spans
// and costs no second look; when some row has a nonzero outside its span, every span is
// found again (and every norm summed again), in a second pass. The tests are made once for
// all the rows and the norms reduced a SIMD packet of rows at a time, so that no row waits on a
// horizontal reduction of its own: on the controller-shaped C (150 × 70) the pass takes
// half the time of one that copied, scanned and tested row by row (docs/qp.md, session 16).
// Allocation-free.
RowScan scanRows(const RowMajorMatrix& M, RowMajorMatrix* padded,
                 Eigen::Ref<Eigen::VectorXd> squared_norm, std::vector<NonzeroSpan>& spans);

}  // namespace servowalk::qp
