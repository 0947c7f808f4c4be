// Space resection: the exterior orientation of one photo from its image
// observations of points with known object coordinates.
//
// Start (a near-vertical photo, as in aerial blocks): in level axes at the
// centroid of the points (the frame axes in utm and local, local-level ENU at
// the centroid in geocentric), the plane similarity
//     (E, N) = t + s Rz(kappa) (v_x, v_y),
// fitted by least squares to the points' horizontal coordinates and their
// image vectors v = (v_x, v_y, -c) (BlockCollinearity::image_vector_m), gives
// kappa, omega = phi = 0 and X0 = (t, mean height + s c): with R = Rz(kappa)
// the collinearity condition P - X0 = s R v holds for a level photo over
// flat ground.
// Then the least-squares adjustment of the six parameters from the
// collinearity residuals, weighted by the images' a priori sigmas, with the
// points held (image_problem.hpp: lsq's Gauss-Newton with the
// Levenberg-Marquardt fallback and its stopping rules).
//
// Fails (eo absent, `failure` says why) with fewer than kMinResectionPoints
// points, with points that leave the orientation undetermined (collinear
// points: the normal matrix scaled to unit diagonal has an eigenvalue below
// kResectionMinEigenvalue), when a point lies behind the camera at the
// start, or without convergence in kResectionMaxIterations.
#pragma once

#include "alidade/models/photogrammetry/collinearity.hpp"

#include <Eigen/Core>

#include <optional>
#include <span>
#include <string>

namespace alidade::models {

struct Resection {
  std::optional<ExteriorOrientation> eo;
  int points = 0;       // image observations of known points used
  std::string failure;  // why eo is absent
};

inline constexpr int kMinResectionPoints = 3;  // 6 equations for 6 unknowns
inline constexpr double kResectionMinEigenvalue = 1e-12;
inline constexpr int kResectionMaxIterations = 30;

// `images`: indices into Block::images, all of one photo; `point_m`: per
// point of the block, its object coordinates when known. Observations of
// points without coordinates are not used.
Resection resect_photo(const BlockCollinearity& collinearity, std::span<const int> images,
                       std::span<const std::optional<Eigen::Vector3d>> point_m);

}  // namespace alidade::models
