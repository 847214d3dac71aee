#pragma once

#include <cstdint>

namespace servowalk::qp {

// Which block of a Problem a constraint belongs to.
enum class ConstraintKind : std::uint8_t {
  kEquality,    // row of A x = b
  kInequality,  // row of l ≤ C x ≤ u
  kBound,       // component of x_lower ≤ x ≤ x_upper
};

// Which side of a two-sided constraint holds with equality (kLower for an equality row).
enum class Side : std::uint8_t { kLower, kUpper };

// One constraint of the active set: row `index` of its block, held at `side`.
// A previous result's active set is a valid warm start for the next solve.
struct ActiveConstraint {
  ConstraintKind kind = ConstraintKind::kEquality;
  Side side = Side::kLower;
  int index = 0;

  friend bool operator==(const ActiveConstraint&, const ActiveConstraint&) = default;
};

}  // namespace servowalk::qp
