// report.txt: the human report of one adjustment, in the style of
// GeoTeX/ACX and the ICC paper's tables, rendered from the AdjustmentResult
// alone. Sections, in order: failure banner (only when the adjustment did not
// converge: why, prominently at the top), run (program, version, start,
// command line), project summary, a priori sigmas per group and their
// source, iteration log (each solve labelled), sigma0 and the global test,
// variance components, RMS of residuals per group, precision summary (sigmas
// of photos and tie points, external reliability), auxiliary parameters
// (boresight as D M S with arc-second sigmas; fixed ones folded), camera
// calibration, hypothesis tests, residuals of control and check points,
// check points, GPS and IMU residuals per photo, correlations, robust
// reweighting, data-snooping rejections, largest residuals, timing, convergence.
// Units: image residuals in um, GPS and ground in m, IMU and angles in
// arc-seconds, times in s; c, x0, y0 in mm.
#pragma once

#include "alidade/models/pipeline/adjustment_result.hpp"

#include <ostream>

namespace alidade::io {

void write_report(const models::AdjustmentResult& result, std::ostream& out);

}  // namespace alidade::io
