// Forward intersection of one object point from its image observations in
// photos of known exterior orientation (the orientations are not adjusted).
//
// 1. Least-squares ray intersection: with the rays (C_i, d_i) of
//    BlockCollinearity::ray (unit d_i, distortion-corrected image vectors),
//    the point P closest to all rays in the sum of squared distances solves
//        sum_i (I - d_i d_i^T) (P - C_1) = sum_i (I - d_i d_i^T) (C_i - C_1),
//    written relative to the first centre C_1 so that geocentric coordinates
//    (6.4e6 m) keep their precision.
// 2. From there, the least-squares adjustment of the point from the
//    collinearity residuals weighted by the images' a priori sigmas, with
//    the photos held (image_problem.hpp: lsq's Gauss-Newton with the
//    Levenberg-Marquardt fallback and its stopping rules), the forward
//    intersection adjustment of the seed paper's section 3.2 and what the
//    bundle adjustment minimises; for error-free images both steps give the
//    same point.
//
// The intersection fails (point_m absent, `failure` says why) with fewer
// than two rays from oriented photos, when the largest angle between two
// rays is below kMinIntersectionAngle_rad (the error along the ray is then
// more than 1 / angle = 100 times the error across it), when the point of
// step 1 lies behind a camera, when the rays leave it undetermined, or
// without convergence in kIntersectionMaxIterations.
#pragma once

#include "alidade/models/photogrammetry/collinearity.hpp"

#include <Eigen/Core>

#include <optional>
#include <span>
#include <string>

namespace alidade::models {

struct Intersection {
  std::optional<Eigen::Vector3d> point_m;  // frame coordinates
  int rays = 0;                            // image observations in oriented photos
  std::string failure;                     // why point_m is absent
};

inline constexpr double kMinIntersectionAngle_rad = 0.01;
inline constexpr int kIntersectionMaxIterations = 10;

// `images`: indices into Block::images, all of one point; `eo_of_photo`: per
// photo of the block, its exterior orientation when oriented. Image
// observations of photos without one are not rays.
Intersection intersect_point(const BlockCollinearity& collinearity, std::span<const int> images,
                             std::span<const std::optional<ExteriorOrientation>> eo_of_photo);

}  // namespace alidade::models
