// One adjustment of a problem: the normal-equation structure is built once
// (pattern, fill-reducing ordering, symbolic factorisation) and serves every
// Gauss-Newton / Levenberg-Marquardt iteration, every re-adjustment after
// observations are switched off (data snooping), and the covariance.
#pragma once

#include "alidade/lsq/covariance.hpp"
#include "alidade/lsq/problem.hpp"
#include "alidade/lsq/solver.hpp"

#include <memory>

namespace alidade::lsq {

struct LinearizedSystem;

class Adjustment {
 public:
  Adjustment(Problem& problem, SolverOptions options);
  ~Adjustment();

  // Iterates from the problem's current values; the problem holds the estimates afterwards.
  SolverSummary solve();
  // Cofactors at the current state, from the same structure. Throws
  // std::runtime_error when the options are invalid (SolverOptions::validate)
  // or, as Covariance does, when the normal equations are singular there.
  Covariance covariance() const;
  LinearSolverType path() const;
  // Frees the structure (normal equations, factor) once no solve and no
  // covariance will follow, so that its memory serves what comes next (the
  // result records of a large block) instead of fresh pages; a later solve()
  // or covariance() throws std::logic_error.
  void release_structure();

 private:
  Problem& problem_;
  SolverOptions options_;
  std::unique_ptr<LinearizedSystem> system_;
};

}  // namespace alidade::lsq
