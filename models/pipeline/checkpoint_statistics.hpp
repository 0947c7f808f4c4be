// The statistics of the check-point differences (AdjustmentResult::checkpoints,
// given - intersected in X Y H, frame axes, m), computed once with the result
// and only formatted by its readers: report.txt's check-point table, the
// georeference report's Table 1, checkpoint_differences.svg's title and the
// summary line of `alidade georeference`.
//
// Per axis X Y H over the check points that were intersected, each component
// skipped where it is not a number (a coordinate not given):
//  - difference: the ComponentStatistics (models/pipeline/component_statistics.hpp)
//    of the differences d_i, given - intersected (the sign of `mean`);
//  - predicted_sigma: direct georeferencing only, of the predicted sigmas s_i
//    of the components counted in `difference` that have one; its rms
//    sqrt(sum s_i^2 / count) is the RMS the propagated sigmas predict, to set
//    beside difference.rms, and their ratio observed_over_predicted =
//    difference.rms / predicted_sigma.rms. After an adjustment (no predicted
//    sigmas) its count is 0 and the ratio NaN.
#pragma once

#include "alidade/models/pipeline/component_statistics.hpp"

#include <array>
#include <cstdint>

namespace alidade::models {

struct AdjustmentResult;

struct CheckpointStatistics {
  std::int64_t intersected = 0;                   // check points with a difference (no failure)
  std::array<ComponentStatistics, 3> difference;  // X Y H, m
  std::array<ComponentStatistics, 3> predicted_sigma;  // X Y H, m
  std::array<double, 3> observed_over_predicted{};     // X Y H
};

// From result.checkpoints, once they are in their final axes (after a
// rigorous utm block's result is expressed in E N h).
CheckpointStatistics checkpoint_statistics(const AdjustmentResult& result);

}  // namespace alidade::models
