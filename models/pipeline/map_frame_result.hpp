// The result of adjusting a UTM block in its Cartesian map frame
// (models/geometry/map_frame_block.hpp), expressed back in UTM terms, so
// that every report shows E N h as the user gave them:
//  - photo positions, point coordinates and GPS drift shifts and velocities
//    in E N h (drifts in the grid axes at the block centre); their sigmas
//    sigma_i = sqrt(sum_j J_ij^2 sigma_j^2) with J = d(E, N, h)/d p_local at
//    the point (the correlations of a position's components are not in the
//    result; horizontally J is k times the rotation by the meridian
//    convergence gamma, about (lon - lon0) sin lat, so neglecting them errs
//    by at most |sin 2 gamma| |rho| relative: 3.5 % |rho| at 1.5 deg from the
//    central meridian at latitude 41.6 deg, nothing for heights);
//  - photo attitudes relative to the grid at the photo;
//  - GPS and control residuals and external reliability in
//    E N h axes (J v), their sigmas and MDBs as above; check point
//    differences in E N h axes;
//  - the block with the adjusted values in UTM, and the utm frame.
// Redundancy numbers, w and tau are those of the Cartesian components.
#pragma once

#include "alidade/models/block.hpp"
#include "alidade/models/geometry/map_frame.hpp"
#include "alidade/models/pipeline/adjustment_result.hpp"

namespace alidade::models {

void utm_result_from_cartesian(const MapFrame& map, const Block& utm_block,
                               AdjustmentResult& result);

}  // namespace alidade::models
