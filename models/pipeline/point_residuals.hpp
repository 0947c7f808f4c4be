// The residuals of every control and check point: its ground coordinates and
// the image coordinates of each of its rays, v = computed - observed (SI, m).
//
//  - control point: the residuals of its coordinate observation (adjusted -
//    given, frame axes; NaN for a coordinate not given) and of its image
//    observations, from the adjustment;
//  - check point (not in the adjustment): intersected - given (the negated
//    check-point difference, AdjustmentResult::checkpoints, same axes), and
//    the image residuals of its rays at the intersected point with the
//    adjusted orientations and calibration (models/photogrammetry/collinearity.hpp);
//    all NaN when it could not be intersected.
#pragma once

#include "alidade/models/block.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace alidade::models {

struct AdjustmentResult;

struct RayResidual {
  std::string photo;
  Eigen::Vector2d residual_m = Eigen::Vector2d::Zero();  // x, y; NaN when not computed
  bool rejected = false;                                 // control: rejected by data snooping
};

struct PointResiduals {
  std::string point;
  PointKind kind = PointKind::control;                   // control or check
  Eigen::Vector3d residual_m = Eigen::Vector3d::Zero();  // X Y Z (check: X Y H as checkpoints)
  std::vector<RayResidual> rays;
};

// After fill_observations and fill_checkpoints (result.block holds the estimates).
std::vector<PointResiduals> point_residuals(const AdjustmentResult& result);

// (Re)sets the coordinate residuals of `points` from result.observations and
// result.checkpoints: after the result of a rigorous utm block is expressed in
// E N h axes (models/pipeline/map_frame_result.hpp); the image residuals of
// the rays do not depend on the frame.
void set_point_coordinate_residuals(const AdjustmentResult& result,
                                    std::vector<PointResiduals>& points);

}  // namespace alidade::models
