// The residual statistics of an adjustment that was not solved
// (models/pipeline/last_state.hpp), for report.txt's "Last state" section:
// the residuals v = computed - observed at the last values normalised by
// their a priori sigma, v / sigma (no redundancy numbers being available),
// over the observations not rejected:
//  - per kind (by name, in alphabetical order): the ComponentStatistics
//    (models/pipeline/component_statistics.hpp) of v / sigma, whose
//    `skipped` counts the components where the model is undefined;
//  - per photo with image rays: its rays, the statistics of its image
//    residuals x and y (m) and of their v / sigma, the photos in descending
//    order of the RMS of v / sigma (the worst first), and the unit of the
//    ray kind's image coordinates they are shown in.
#pragma once

#include "alidade/models/observations/observation_kind.hpp"
#include "alidade/models/pipeline/component_statistics.hpp"

#include <string>
#include <vector>

namespace alidade::models {

struct AdjustmentResult;

struct KindLastState {
  std::string kind;                // ObservationKindInfo::name
  ComponentStatistics normalised;  // v / sigma
};

struct PhotoLastState {
  std::string photo;
  int rays = 0;
  ComponentStatistics x, y;        // image residuals, m
  ComponentStatistics normalised;  // v / sigma of x and y
};

struct LastStateSummary {
  std::vector<KindLastState> kinds;
  std::vector<PhotoLastState> photos;
  const NaturalUnit* ray_unit = nullptr;  // of the image coordinates, when there are rays
};

// From result.observations at the last values (in their final axes).
LastStateSummary summarise_last_state(const AdjustmentResult& result);

}  // namespace alidade::models
