// The estimates as CSV tables (docs/results.md), for the next program in a
// production chain (orthophoto, stereo plotting, dense matching):
//
// eo.csv, one line per photo with an estimated orientation:
//   photo,X,Y,Z,omega,phi,kappa,sigma_X,sigma_Y,sigma_Z,sigma_omega,sigma_phi,sigma_kappa
// X Y Z in the frame's units and axes (m: ECEF, E N h or local E N U), the
// attitude and its sigmas in degrees (the photo attitude of
// docs/project-format.md "Conventions"), sigmas a posteriori (adjust) or
// propagated a priori (georeference).
//
// points.csv, one line per estimated point:
//   point,kind,X,Y,Z,sigma_X,sigma_Y,sigma_Z,rays
// kind tie, control or check; rays the image observations of the point in
// the run. adjust lists the points it adjusts (tie and control; check points
// are compared in result.json's `checkpoints`), georeference every point it
// intersected.
//
// Values are written with 17 significant digits (the double itself), so a
// reader gets result.json's numbers back.
#pragma once

#include "alidade/models/pipeline/adjustment_result.hpp"

#include <ostream>

namespace alidade::io {

void write_eo_csv(const models::AdjustmentResult& result, std::ostream& out);
void write_points_csv(const models::AdjustmentResult& result, std::ostream& out);

}  // namespace alidade::io
