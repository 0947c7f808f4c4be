// The production summaries; see production_summaries.hpp.
#include "alidade/models/pipeline/production_summaries.hpp"

namespace alidade::models {

void fill_production_summaries(const BlockProblem& built, AdjustmentResult& result) {
  result.a_priori_sigmas = a_priori_sigmas(built, result);
  result.precision = summarise_precision(result);
  result.point_residuals = point_residuals(result);
}

void express_production_summaries_in_utm(AdjustmentResult& result) {
  result.precision = summarise_precision(result);
  set_point_coordinate_residuals(result, result.point_residuals);
}

}  // namespace alidade::models
