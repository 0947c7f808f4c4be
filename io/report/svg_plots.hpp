// SVG figures of one adjustment, rendered from the AdjustmentResult alone
// (plain SVG 1.1 text, no library), in the style of the ICC paper's figures:
//   attitude_residuals.svg      IMU residuals per photo along each strip, in
//                               arc-seconds: roll, pitch and heading panels
//                               (Figures 5, 6, 8, 9), a polyline and a +/- a
//                               priori sigma band per strip and panel in the
//                               strip's colour (io/report/svg_plots_sensors.hpp);
//   gps_residuals.svg           the same for the GPS residuals, X Y Z in m;
//   block_layout.svg            plan view: strips as lines with the IDs of
//                               their first and last photos, footprints,
//                               projection centres, control and check points
//                               labelled, flying heights by dash pattern, the
//                               ray fan when PlotOptions::ray_fan
//                               (io/report/svg_plots_layout.hpp; Figures 1-4, 7);
//   checkpoint_differences.svg  given - intersected at the check points:
//                               planimetric vectors, scaled, and height bars
//                               (Figure 10), none for a coordinate not given;
//                               the title gives the result's RMS per axis
//                               (models/pipeline/checkpoint_statistics.hpp).
// Positions come from AdjustmentResult::block (photo eo, point approx or
// given). Plans are in the frame's E N axes; a geocentric block is shown on
// the tangent plane at the centroid of its photo centres (sphere normal, a
// picture, not a map projection). Every file is written to a temporary name
// in `dir` and renamed, so a reader never sees a partial figure. Throws
// std::runtime_error when a file cannot be written.
#pragma once

#include "alidade/models/pipeline/adjustment_result.hpp"

#include <filesystem>

namespace alidade::io {

inline constexpr std::size_t kMaxLayoutRays = 20000;

struct PlotOptions {
  bool ray_fan = false;  // block_layout.svg: a line from each photo centre to each of its points
};

void write_plots(const models::AdjustmentResult& result, const std::filesystem::path& dir,
                 const PlotOptions& options = {});

}  // namespace alidade::io
