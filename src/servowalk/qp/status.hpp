#pragma once

#include <string_view>

namespace servowalk::qp {

// Outcome of one solve. Only kOptimal comes with a solution; for every other status the
// result's x is the last iterate and must not be used as a command.
enum class Status {
  kOptimal,           // KKT conditions hold to the solver's tolerances
  kInfeasible,        // no x satisfies the constraints (Goldfarb & Idnani 1983, step 2c(i))
  kIterationLimit,    // Options::max_iterations reached before optimality
  kNotConvex,         // H (+ regularisation) is not numerically positive definite
  kInvalidInput,      // mismatched sizes, NaN or Inf in the data, l > u, or a bad warm start
  kNumericalFailure,  // a non-finite iterate appeared; never reported as optimal
};

[[nodiscard]] std::string_view toString(Status status);

}  // namespace servowalk::qp
