#pragma once

#include <Eigen/Core>
#include <vector>

#include "servowalk/qp/nonzero_span.hpp"
#include "servowalk/qp/problem.hpp"

namespace servowalk::qp {

// What scanRows found.
struct RowScan {
  bool finite = true;          // every entry of the rows is finite
  bool spans_changed = false;  // some row had a nonzero outside its span, found again
};

// The solver's look at C's rows in every solve:
// - checks that every entry is finite;
// - copies the rows into `padded` when that is not null (C's rows followed by zeros to a
//   multiple of kPaddedRows columns, padding.hpp, which the copy keeps);
// - sums the squares of each row into squared_norm(i);
// - checks that each row is still zero outside spans[i], and finds the span again of a row
//   that is not (spans_changed).
// A matrix refilled with the same pattern (a controller's tick after tick) keeps its spans.
// Allocation-free.
RowScan scanRows(const RowMajorMatrix& M, RowMajorMatrix* padded,
                 Eigen::Ref<Eigen::VectorXd> squared_norm, std::vector<NonzeroSpan>& spans);

}  // namespace servowalk::qp
