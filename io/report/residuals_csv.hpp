// residuals.csv: one line per observation component of an AdjustmentResult,
// header `kind,photo,point,component,residual,sigma,redundancy,w,mdb,rejected,weight`.
// component is x,y (image), X,Y,Z (gps, control; frame axes) or
// roll,pitch,heading (imu), only those in the adjustment
// (models/observations/observation_kind.hpp: the observed coordinates of a gps record,
// the observed angles of an imu record, the observed, not fixed,
// coordinates of a control point); residual (v = computed - observed), sigma (a
// priori, with the group's variance factor) and mdb in SI units (m, rad);
// rejected is 0 or 1; weight is the robust weight factor of the observation
// the component belongs to (ObservationResult::weight: 1 unless robust
// reweighting down-weighted it in the final adjustment). IDs are written as
// they are (they hold no blanks; a comma or quote makes the field double
// quoted).
#pragma once

#include "alidade/models/pipeline/adjustment_result.hpp"

#include <ostream>

namespace alidade::io {

void write_residuals_csv(const models::AdjustmentResult& result, std::ostream& out);

}  // namespace alidade::io
