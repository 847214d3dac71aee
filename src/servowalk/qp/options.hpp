#pragma once

namespace servowalk::qp {

// Settings of the dual active-set solver. The defaults suit problems scaled to O(1) data.
struct Options {
  // Upper limit on active-set changes (each constraint added or dropped) in one solve.
  int max_iterations = 1000;
  // A constraint counts as violated when its residual divided by the norm of its row
  // exceeds this (same unit as x).
  double primal_tolerance = 1e-10;
  // A candidate normal n is taken as linearly dependent on the active ones when the part
  // of L⁻¹n outside their span is below this fraction of ‖L⁻¹n‖.
  double dependency_tolerance = 1e-10;
  // H + regularisation·I is factored instead of H, so that a semidefinite H can be solved
  // (the result then solves the regularised problem). 0 reports such an H as kNotConvex.
  double regularisation = 0.0;
  // H is reported kNotConvex when a Cholesky pivot falls below this fraction of the
  // largest diagonal entry of H, i.e. for a condition number above about its inverse.
  double min_relative_pivot = 1e-14;
};

}  // namespace servowalk::qp
