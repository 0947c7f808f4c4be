// Approximate values for the adjustment, so that a user never has to supply
// them: Photo::eo for every photo and Point::approx for every tie point with
// image observations and every control point with an unobserved coordinate.
//
// 1. A photo keeps its `eo=`; otherwise a photo with a GPS position of all
//    three coordinates and a full IMU attitude is oriented from them with the
//    mount's lever arm and boresight (models/photogrammetry/gps_imu_orientation.hpp). Photos with
//    neither (a GPS position alone, a planimetric or height-only GPS
//    position, or an IMU attitude without heading, included) are left to
//    space resection.
// 2. Known points: points with an approximation (Point::approx, e.g.
//    `point ID X Y Z`) and control points with all three coordinates given.
//    Check points and their image observations are never used.
// 3. Repeated until nothing changes: every point still to be approximated is
//    forward intersected from the oriented photos that see it
//    (models/photogrammetry/forward_intersection.hpp), and every photo not yet oriented is
//    oriented by space resection from its image observations of known or
//    intersected points (models/photogrammetry/space_resection.hpp). So photos without GPS/IMU
//    that are connected through tie points to oriented photos get oriented,
//    one overlap per round.
// 4. When photos were resected, every intersected point is intersected once
//    more from all the photos that are then oriented. A control point's observed coordinates
//    replace the intersected ones in its approximation.
//
// Anything that cannot be approximated is an InputError at the photo's or
// point's record (Photo::where, Point::where) saying why; photos are reported
// before points, whose failure usually follows from theirs.
#pragma once

#include "alidade/models/block.hpp"

namespace alidade::models {

void compute_approximations(models::Block& block);

}  // namespace alidade::models
