// The least-squares problem of some image observations of a block, for the
// small adjustments outside the bundle adjustment: space resection (one
// photo free, the points it sees held) and forward intersection (one point
// free, the photos that see it held).
//
// Each observation is the collinearity model of
// models/observations/image_observation.hpp with its camera's calibration
// held at the given values (BlockCollinearity), weighted by the image's a
// priori sigmas (BlockCollinearity::sigma_m), so that the estimate minimises
// the weighted sum of squared image residuals, as the bundle adjustment
// does. adjust() runs lsq::Adjustment (Gauss-Newton with the
// Levenberg-Marquardt fallback, lsq/solver.hpp) on the dense path and one
// thread; its stopping rules, rank check and terminations are the engine's
// but for one case. The engine's rules judge a correction against the a
// posteriori sigmas and the change of v^T P v; with error-free images (the
// synthetic blocks of the tests, or a start that already is the solution)
// v^T P v ends at its rounding floor, sigma0^ -> 0, and a correction of
// rounding noise in units of rounding noise never counts as small. A state
// whose v^T P v is at most kExactFitVtpv = (1e-4)^2 in a priori units is
// within about 1e-4 a priori sigmas of the least-squares solution (the
// correction to it, sqrt(dx^T N dx), is at most the length of the whitened
// residual vector): such a stop without convergence counts as converged.
#pragma once

#include "alidade/lsq/problem.hpp"
#include "alidade/lsq/solver.hpp"
#include "alidade/models/photogrammetry/collinearity.hpp"

#include <Eigen/Core>

#include <span>
#include <vector>

namespace alidade::models {

inline constexpr double kExactFitVtpv = 1e-8;

class ImageProblem {
 public:
  // Keeps a reference to `collinearity`, which must outlive this object.
  explicit ImageProblem(const BlockCollinearity& collinearity);

  // Photo p of the block with exterior orientation `eo`, free or held.
  lsq::BlockId add_photo(int photo, const ExteriorOrientation& eo, bool free);
  // Point q of the block at `point_m` (frame coordinates), free or held.
  lsq::BlockId add_point(int point, const Eigen::Vector3d& point_m, bool free);
  // Image observation `image` (index into Block::images) of the point block
  // `point` in the photo block `photo`.
  void add_image(int image, lsq::BlockId photo, lsq::BlockId point);

  // Adjusts the free blocks from their values; an eigenvalue of the
  // equilibrated normal matrix below `rank_tolerance` is a rank deficiency.
  lsq::SolverSummary adjust(int max_iterations,
                            double rank_tolerance = lsq::SolverOptions{}.rank_tolerance);
  std::span<const double> values(lsq::BlockId block) const { return problem_.values(block); }

 private:
  lsq::BlockId camera_block(int camera);

  const BlockCollinearity& collinearity_;
  lsq::Problem problem_;
  lsq::GroupId group_;
  std::vector<lsq::ModelId> model_of_camera_;  // -1 until the camera is used
  std::vector<lsq::BlockId> block_of_camera_;  // -1 until the camera is used
};

}  // namespace alidade::models
