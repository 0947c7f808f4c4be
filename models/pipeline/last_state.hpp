// The result of an adjustment that was not solved (no convergence, rank
// deficiency, cofactors not available): the last state, so that the outputs
// show why. Every observation with its residual v = computed - observed at
// the last values (NaN where the model is undefined there) and its a priori
// sigma; the group RMS of those residuals and their statistics per kind and
// photo (models/pipeline/last_state_summary.hpp); every reported parameter with its
// last value, given value and difference; the block with the last values.
// What needs cofactors (parameter sigmas, redundancy numbers, w-tests, MDB,
// correlations, tests, check points) is NaN or left empty.
#pragma once

#include "alidade/models/pipeline/adjustment_result.hpp"
#include "alidade/models/problem_builder.hpp"

#include <Eigen/Core>

namespace alidade::models {

// `given` holds the parameter values before the first solve.
void fill_last_state(const BlockProblem& built, const Eigen::VectorXd& given,
                     AdjustmentResult& result);

}  // namespace alidade::models
