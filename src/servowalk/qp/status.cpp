#include "servowalk/qp/status.hpp"

namespace servowalk::qp {

std::string_view toString(Status status) {
  switch (status) {
    case Status::kOptimal:
      return "optimal";
    case Status::kInfeasible:
      return "infeasible";
    case Status::kIterationLimit:
      return "iteration limit";
    case Status::kNotConvex:
      return "not convex";
    case Status::kInvalidInput:
      return "invalid input";
    case Status::kNumericalFailure:
      return "numerical failure";
  }
  return "unknown";
}

}  // namespace servowalk::qp
