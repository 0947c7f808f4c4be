// The statistics of the check-point differences; see checkpoint_statistics.hpp.
#include "alidade/models/pipeline/checkpoint_statistics.hpp"

#include "alidade/models/pipeline/adjustment_result.hpp"

#include <cmath>

namespace alidade::models {

CheckpointStatistics checkpoint_statistics(const AdjustmentResult& result) {
  CheckpointStatistics out;
  std::array<ComponentAccumulator, 3> difference, predicted_sigma;
  for (const CheckpointResult& checkpoint : result.checkpoints) {
    if (!checkpoint.failure.empty()) continue;
    ++out.intersected;
    for (int a = 0; a < 3; ++a) {
      if (!std::isfinite(checkpoint.difference(a))) continue;
      difference[a].add(checkpoint.difference(a));
      predicted_sigma[a].add(checkpoint.predicted_sigma(a));
    }
  }
  for (int a = 0; a < 3; ++a) {
    out.difference[a] = difference[a].statistics();
    out.predicted_sigma[a] = predicted_sigma[a].statistics();
    out.observed_over_predicted[a] = out.difference[a].rms / out.predicted_sigma[a].rms;
  }
  return out;
}

}  // namespace alidade::models
