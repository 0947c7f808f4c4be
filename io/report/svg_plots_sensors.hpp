// The residual plot of the observations of a photo itself (GPS positions,
// IMU attitudes): one panel per component of the kind's full set, photos
// along the x axis strip by strip (time order within a strip, a gap between
// strips), per strip a polyline of the residuals (v = computed - observed,
// the kind's natural unit) in its own colour over a band of +/- the a priori
// sigma (with the group's variance factor) of each photo's observation, and
// the strip IDs over the first panel in the same colours (the ICC paper's
// Figures 5, 6, 8, 9).
#pragma once

#include "alidade/models/observations/observation_kind.hpp"
#include "alidade/models/pipeline/adjustment_result.hpp"

#include <string>

namespace alidade::io::svg {

// The SVG text; `missing` in the figure when there are no such observations.
std::string photo_residual_plot(const models::AdjustmentResult& result,
                                models::ObservedQuantity quantity, const std::string& title,
                                const std::string& missing);

}  // namespace alidade::io::svg
