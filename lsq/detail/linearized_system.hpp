// The normal equations of a problem together with the linear solver chosen
// for them: the structure (pattern, ordering, symbolic analysis) that one
// adjustment builds once and reuses for every iteration and the covariance.
#pragma once

#include "alidade/lsq/detail/linear_solver.hpp"
#include "alidade/lsq/detail/normal_equations.hpp"
#include "alidade/lsq/solver.hpp"

#include <memory>

namespace alidade::lsq {

struct LinearizedSystem {
  LinearSolverType path;
  NormalEquations equations;
  std::unique_ptr<LinearSolver> solver;
};

// Chooses the path (automatic: sparse_schur when blocks are eliminated,
// dense below options.dense_unknown_limit unknowns, sparse_plain otherwise)
// and builds the structure for the problem; the sparse paths factor with
// options.factorization.
std::unique_ptr<LinearizedSystem> make_linearized_system(const Problem& problem,
                                                         const SolverOptions& options);

}  // namespace alidade::lsq
