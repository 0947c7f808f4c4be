// The block-layout plan (block_layout.svg, io/report/svg_plots.hpp), drawn
// from AdjustmentResult::block (adjusted photo centres, point positions):
//  - per photo its footprint, the convex hull of the plan positions of the
//    points it observes (class "footprint"), and its centre as a cross ("centre");
//  - per strip a line through its photo centres in time order ("strip-line"),
//    a colour per strip, the IDs of its first and last photo at its ends
//    ("photo-label") and the strip ID at its start ("strip-label");
//  - flying heights distinguished by the line's dash: strips are grouped by
//    the mean height of their photo centres (a new group where sorted mean
//    heights differ by more than kFlyingHeightGap_m), one dash pattern per
//    group, listed in the legend with its mean height;
//  - control points (filled red, "control") and check points (open green,
//    "check") with their IDs ("point-label");
//  - optionally the ray fan: a line from each photo centre to each of its
//    points ("ray"; at most kMaxLayoutRays, evenly subsampled beyond).
#pragma once

#include "alidade/models/pipeline/adjustment_result.hpp"

#include <string>

namespace alidade::io::svg {

inline constexpr double kFlyingHeightGap_m = 50;

std::string block_layout(const models::AdjustmentResult& result, bool ray_fan);

}  // namespace alidade::io::svg
