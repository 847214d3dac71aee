#pragma once

#include "servowalk/qp/problem.hpp"

namespace servowalk::qp::testing {

// A QP shaped like one tick of the whole-body controller (src/servowalk/wbc): 70 variables
// (38 accelerations of a 32-joint floating base, 32 friction-cone weights), 20 equalities
// (6 floating-base dynamics rows over all variables, 14 contact rows over accelerations),
// 150 two-sided rows (torque limits over all variables, and rows over accelerations) and
// λ ≥ 0 as bounds; a least-squares task cost plus ε‖x‖². Rows and cost are drawn so that
// about 30 inequalities are active at the optimum. `perturbation` moves every datum by that
// relative amount with a second seed, as the next control tick would.
Problem controllerProblem(unsigned seed, double perturbation = 0.0, unsigned perturbation_seed = 1);

// The walking MPC QP of Herdt et al. 2010 (src/servowalk/walking): N = 16 samples of T = 0.1 s,
// jerk of the CoM along x and y plus two free footsteps (36 variables), ZMP kept inside the
// rotated, shrunk support foot at every sample (32 two-sided rows, 64 one-sided) and a
// reachability pentagon for each footstep (10 one-sided rows). `phase` (0..1) is how far the
// current step has gone and `com_velocity` the CoM's initial forward speed in m/s.
Problem walkingMpcProblem(double phase = 0.6, double com_velocity = 0.15);

}  // namespace servowalk::qp::testing
