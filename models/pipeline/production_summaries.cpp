// The production summaries; see production_summaries.hpp.
#include "alidade/models/pipeline/production_summaries.hpp"

#include "alidade/models/pipeline/checkpoint_statistics.hpp"
#include "alidade/models/pipeline/last_state_summary.hpp"

namespace alidade::models {

void fill_production_summaries(const BlockProblem& built, AdjustmentResult& result) {
  result.a_priori_sigmas = a_priori_sigmas(built, result);
  result.precision = summarise_precision(result);
  result.point_residuals = point_residuals(result);
  result.checkpoint_statistics = checkpoint_statistics(result);
}

void express_production_summaries_in_utm(AdjustmentResult& result) {
  result.precision = summarise_precision(result);
  set_point_coordinate_residuals(result, result.point_residuals);
  result.checkpoint_statistics = checkpoint_statistics(result);
  // Not solved: from the residuals in E N h (none without observations).
  if (!result.last_state.kinds.empty()) result.last_state = summarise_last_state(result);
}

}  // namespace alidade::models
