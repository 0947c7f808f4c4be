// The adjustment pipeline of one block, from parsed project to the
// AdjustmentResult every report renders from (io/adjustment_result.hpp).
//
// adjust_block(block, options):
//  1. approximations (io/approximations.hpp) and the lsq problem
//     (models/problem_builder.hpp); both throw models::InputError for what
//     cannot be adjusted;
//  2. solves with one lsq::Adjustment (solver settings from Block::adjust:
//     iterations, tolerance = correction tolerance);
//  3. vce=on: Foerstner variance factors per group are iterated (factor :=
//     estimated factor, re-solve) until every factor changes by less than 1 %,
//     at most 10 rounds;
//  4. snooping=on: the active observation with the largest |w| above
//     TestSettings::w_critical() is switched off and the block re-solved,
//     repeated (each rejection recorded), at most 1000 rejections;
//  5. covariance, reliability, group statistics, global test (alpha from
//     Block::adjust), parameters with a posteriori sigmas and t-values,
//     correlations |rho| >= 0.9 among auxiliary parameters, the auxiliary
//     cofactor matrix, an F-test per auxiliary block of H0 "the block keeps
//     its given value", observation results, group RMS, check points.
// A solve that does not converge (or is rank deficient) still returns a
// result: summary.termination and summary.message say why, and the
// statistics that need a solution are left empty. So does a state whose
// cofactors are not available (termination invalid_state), e.g. a
// rejected image observation, whose photo and point then share no active
// observation for lsq::Covariance.
#pragma once

#include "io/adjustment_result.hpp"
#include "lsq/solver.hpp"
#include "models/block.hpp"

#include <functional>
#include <string>

namespace alidade::io {

struct AdjustOptions {
  std::string project;  // the project file, for the result
  int threads = 0;      // assembly threads (0: all hardware threads)
  std::function<void(const lsq::IterationInfo&)> on_iteration;  // progress of every solve
};

AdjustmentResult adjust_block(models::Block block, const AdjustOptions& options);

}  // namespace alidade::io
