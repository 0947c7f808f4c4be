// The summaries a production report shows first (models/pipeline/a_priori_sigmas.hpp,
// precision_summary.hpp, point_residuals.hpp) and the check-point statistics
// (checkpoint_statistics.hpp), filled into the result after its parameters,
// observations and check points.
#pragma once

#include "alidade/models/pipeline/adjustment_result.hpp"
#include "alidade/models/problem_builder.hpp"

namespace alidade::models {

void fill_production_summaries(const BlockProblem& built, AdjustmentResult& result);

// After the result of a rigorous utm block is expressed in E N h
// (models/pipeline/map_frame_result.hpp): the precision summary and the
// coordinate residuals of the points, the check-point statistics and the
// statistics of a last state again, from the converted sigmas, residuals and
// differences. The a priori sigmas stay those of the adjustment (the group
// defaults are the project's; sigmas of the records in the map frame's axes).
void express_production_summaries_in_utm(AdjustmentResult& result);

}  // namespace alidade::models
