// report.txt of `alidade georeference` (docs/results.md, "The report of
// georeference"): what was oriented and with which auxiliary parameters, the
// ICC paper's Table 1 (RMS of given - intersected at the check points in
// X, Y, H) beside the RMS the propagated sigmas predict (both the result's,
// models/pipeline/checkpoint_statistics.hpp), the a priori
// precision of the orientations, and the auxiliary parameters used.
#pragma once

#include "alidade/models/pipeline/adjustment_result.hpp"

#include <ostream>

namespace alidade::io {

void write_georeference_report(const models::AdjustmentResult& result, std::ostream& out);

}  // namespace alidade::io
