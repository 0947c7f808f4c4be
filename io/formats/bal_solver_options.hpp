// The solver options of `alidade bal` (docs/command-line.md): the
// relative-cost rule of Ceres (function_tolerance 1e-6, Ceres' default)
// beside the correction rule, and a first step damped as Ceres'
// Levenberg-Marquardt starts (initial_trust_region_radius 1e4, i.e.
// N + 1e-4 diag(N)), since a BAL start is often far from the solution.
// At most 50 iterations.
#pragma once

#include "alidade/lsq/solver.hpp"

namespace alidade::io {

lsq::SolverOptions bal_solver_options();

}  // namespace alidade::io
