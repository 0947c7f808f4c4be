// The adjustment pipeline of one block, from parsed project to the
// AdjustmentResult every report renders from (models/pipeline/adjustment_result.hpp).
//
// adjust_block(block, options):
//  first, the plausibility checks (models/checks/plausibility.hpp): a value
//     no real project has throws models::InputError naming its record and
//     the likely cause; what is suspect becomes a warning of the result;
//  0. frame utm (model rigorous): the block is converted to its Cartesian
//     map frame (models/geometry/map_frame_block.hpp), adjusted there by the
//     steps below, and the result converted back to UTM terms
//     (models/pipeline/map_frame_result.hpp);
//  1. approximations (models/photogrammetry/approximations.hpp) and the lsq problem
//     (models/problem_builder.hpp); both throw models::InputError for what
//     cannot be adjusted;
//  2. solves with one lsq::AssessedAdjustment, which assesses every solve
//     (covariance, reliability, group statistics; solver settings from
//     Block::adjust: iterations, tolerance = cost tolerance);
//  3. robust=huber|danish (Block::adjust.robust_constant, when given, as
//     Huber's k or the Danish c): iteratively reweighted least squares
//     (lsq/procedures/robust_reweighting.hpp: one weight per observation
//     from its standardised residual, until no weight changes by 0.01 or
//     more, at most 30 rounds; the result says whether they settled). Every
//     observation ending with w < 1 is listed (RobustResult). With
//     snooping=off the final statistics are those of the reweighted
//     adjustment. With snooping=on the robust stage locates the gross
//     errors: the down-weighted observations with t above the w-test's
//     critical value are rejected at once (lsq::reject_suspects, Rejection
//     round 0; not an image observation whose point would be left in fewer
//     than 2 photos), all weights are reset to 1 and the block re-adjusted
//     (lsq::restore_a_priori_weights), so that the data snooping of step 5
//     and every test after it work on an ordinary least-squares adjustment
//     (and test the rejected ones as predictions). The weights are computed
//     with the a priori variance factors; vce=on then estimates the factors
//     of the reweighted (or cleaned) adjustment;
//  4. vce=on: Foerstner variance factors per group are iterated (factor :=
//     estimated factor, re-solve) until every factor changes by less than 1 %,
//     at most 10 rounds (lsq/procedures/variance_components.hpp); a group
//     with redundancy below 10 keeps its a priori factor, and the result
//     says which and whether the factors settled (VarianceComponentResult);
//  5. snooping=on: the active observation with the largest |w| above
//     TestSettings::w_critical() is switched off and the block re-solved,
//     repeated (each rejection recorded), at most 1000 rejections
//     (lsq/procedures/data_snooping.hpp); an image observation whose point
//     would be left in fewer than 2 photos is never rejected (one ray does
//     not determine the point, and the two rays of a 2-ray point have nearly
//     the same test value);
//  6. from the last solve and its assessment: global test (alpha from
//     Block::adjust), parameters with a posteriori sigmas and t-values,
//     correlations |rho| >= 0.9 among auxiliary parameters, the auxiliary
//     cofactor matrix, an F-test per auxiliary block of H0 "the block keeps
//     its given value", observation results, group RMS, check points.
//  7. the rejection guard (models/pipeline/rejection_guard.hpp) and the
//     checks of the finished adjustment (models/checks/result_checks.hpp)
//     add their warnings to AdjustmentResult::warnings.
// A solve that does not converge (or is rank deficient) still returns a
// result: summary.termination and summary.message say why, the
// observations, groups and parameters are those of the last state
// (models/pipeline/last_state.hpp), and the statistics that need a
// solution are left empty. So does a state whose
// cofactors are not available (termination invalid_state, message
// "cofactors not available: ..."; lsq/procedures/assessed_adjustment.hpp),
// e.g. a rejected observation that cannot be tested as a prediction. Every
// other failure propagates as an exception.
#pragma once

#include "alidade/lsq/solver.hpp"
#include "alidade/models/block.hpp"
#include "alidade/models/pipeline/adjustment_result.hpp"
#include "alidade/models/pipeline/progress.hpp"

#include <functional>
#include <string>

namespace alidade::models {

struct AdjustOptions {
  std::string project;  // the project file, for the result
  int threads = 0;      // assembly threads (0: all hardware threads)
  lsq::Factorization factorization = lsq::Factorization::tree;  // of the sparse solves
  std::function<void(const lsq::IterationInfo&)> on_iteration;  // progress of every solve
  // Start and end of every phase (approximations, problem set-up, each solve's
  // solve, cofactors and reliability, result assembly), also kept in
  // AdjustmentResult::phases; each solve labelled in AdjustmentResult::rounds.
  ProgressCallback on_progress;
};

AdjustmentResult adjust_block(models::Block block, const AdjustOptions& options);

}  // namespace alidade::models
