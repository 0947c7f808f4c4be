// Direct georeferencing as a run of its own (`alidade georeference`; ICC
// paper, section 3.1, Table 1), rendered by the same reports as an
// adjustment (models/pipeline/adjustment_result.hpp):
//  - every photo with a full GPS position and IMU attitude is oriented from
//    them and the block's auxiliary parameters, as given or carried from a
//    calibration (models/photogrammetry/gps_imu_orientation.hpp), without
//    any adjustment;
//  - every point is forward intersected from the oriented photos
//    (models/photogrammetry/direct_georeferencing.hpp);
//  - their sigmas are propagated a priori from the GPS, IMU and image sigmas
//    and, when the calibration is carried `weighted`, its covariance
//    (models/photogrammetry/georeferencing_precision.hpp); sigma0 is 1;
//  - check points are compared (given - intersected, X Y H), each with its
//    predicted sigma, and their statistics computed
//    (models/pipeline/checkpoint_statistics.hpp);
//  - the oriented photos are counted with the mean and largest of their
//    sigmas (AdjustmentResult::orientation_precision).
// Parameters: photo.ID.* and point.ID.* as intersected (state "free", given
// = the project's approximation where it has one), the auxiliary parameters
// as used ("fixed", or "weighted" with the calibration's sigmas). frame utm
// (model rigorous) is georeferenced in its Cartesian map frame and the
// result converted back, as adjust_block does. Observations, groups and
// tests stay empty: nothing is adjusted.
#pragma once

#include "alidade/models/block.hpp"
#include "alidade/models/pipeline/adjustment_result.hpp"

namespace alidade::models {

AdjustmentResult georeference_block(const Block& block, const std::string& project);

}  // namespace alidade::models
