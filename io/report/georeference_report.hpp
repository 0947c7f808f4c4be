// report.txt of `alidade georeference` (docs/results.md, "The report of
// georeference"): what was oriented and with which auxiliary parameters, the
// ICC paper's Table 1 (RMS of given - intersected at the check points in
// X, Y, H) beside the RMS the propagated sigmas predict, the a priori
// precision of the orientations, and the auxiliary parameters used.
#pragma once

#include "alidade/models/pipeline/adjustment_result.hpp"

#include <array>
#include <cmath>
#include <ostream>

namespace alidade::io {

void write_georeference_report(const models::AdjustmentResult& result, std::ostream& out);

// Observed RMS and predicted RMS sqrt(mean sigma^2) per axis X Y H over the
// check points compared in that axis; NaN where none is.
struct CheckpointRms {
  Eigen::Vector3d observed = Eigen::Vector3d::Constant(std::nan(""));
  Eigen::Vector3d predicted = Eigen::Vector3d::Constant(std::nan(""));
  std::array<int, 3> count{0, 0, 0};
};
CheckpointRms checkpoint_rms(const models::AdjustmentResult& result);

}  // namespace alidade::io
