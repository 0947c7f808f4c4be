// Space resection of one photo (see space_resection.hpp).
#include "alidade/models/photogrammetry/space_resection.hpp"

#include "alidade/models/geometry/frames.hpp"
#include "alidade/models/geometry/rotation.hpp"
#include "alidade/models/photogrammetry/image_problem.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

namespace alidade::models {

namespace {

struct Known {
  int image;
  Eigen::Vector3d point_m;
};

// The level-photo start of the file comment.
std::optional<ExteriorOrientation> level_start(const BlockCollinearity& collinearity,
                                               const std::vector<Known>& known) {
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();
  for (const auto& k : known) centroid_m += k.point_m;
  centroid_m /= static_cast<double>(known.size());
  const bool geocentric = collinearity.block().frame.kind == models::FrameKind::geocentric;
  Eigen::Matrix3d frame_from_level = Eigen::Matrix3d::Identity();
  if (geocentric) {
    const models::Geodetic g = models::geodetic_from_ecef(centroid_m);
    frame_from_level = models::ecef_from_enu(g.lat_rad, g.lon_rad);
  }

  // Unknowns (a, b, t_E, t_N) with (a, b) = s (cos kappa, sin kappa).
  Eigen::MatrixXd a(2 * known.size(), 4);
  Eigen::VectorXd l(2 * known.size());
  double mean_height_m = 0, c_m = 0;
  for (size_t i = 0; i < known.size(); ++i) {
    const Eigen::Vector3d level_m = frame_from_level.transpose() * (known[i].point_m - centroid_m);
    const Eigen::Vector3d v = collinearity.image_vector_m(known[i].image);
    a.row(2 * i) << v.x(), -v.y(), 1, 0;
    a.row(2 * i + 1) << v.y(), v.x(), 0, 1;
    l.segment<2>(2 * i) = level_m.head<2>();
    mean_height_m += level_m.z();
    c_m = -v.z();
  }
  mean_height_m /= static_cast<double>(known.size());
  const Eigen::Vector4d s = a.colPivHouseholderQr().solve(l);
  const double scale = std::hypot(s(0), s(1));
  if (!(scale > 0)) return std::nullopt;
  const Eigen::Vector3d x0_m =
      centroid_m + frame_from_level * Eigen::Vector3d(s(2), s(3), mean_height_m + scale * c_m);
  return ExteriorOrientation{x0_m.x(), x0_m.y(), x0_m.z(), 0, 0, std::atan2(s(1), s(0))};
}

}  // namespace

Resection resect_photo(const BlockCollinearity& collinearity, std::span<const int> images,
                       std::span<const std::optional<Eigen::Vector3d>> point_m) {
  Resection out;
  std::vector<Known> known;
  for (const int image : images) {
    const auto& p = point_m[collinearity.block().images[image].point];
    if (p) known.push_back({image, *p});
  }
  out.points = static_cast<int>(known.size());
  if (out.points < kMinResectionPoints) {
    out.failure = "only " + std::to_string(out.points) +
                  " of its image points have known or intersected coordinates; space resection "
                  "needs at least " +
                  std::to_string(kMinResectionPoints);
    return out;
  }
  auto start = level_start(collinearity, known);
  if (!start) {
    out.failure = "its image points do not determine a start for the space resection";
    return out;
  }
  ImageProblem problem(collinearity);
  const lsq::BlockId eo_block = problem.add_photo(collinearity.photo(known.front().image), *start,
                                                  /*free=*/true);
  for (const auto& k : known) {
    const int point = collinearity.block().images[k.image].point;
    problem.add_image(k.image, eo_block, problem.add_point(point, k.point_m, /*free=*/false));
  }
  const lsq::SolverSummary summary =
      problem.adjust(kResectionMaxIterations, kResectionMinEigenvalue);
  switch (summary.termination) {
    case lsq::Termination::converged: {
      ExteriorOrientation eo;
      std::copy_n(problem.values(eo_block).begin(), 6, eo.begin());
      for (int i = 3; i < 6; ++i) eo[i] = models::wrap_angle(eo[i]);
      out.eo = eo;
      break;
    }
    case lsq::Termination::rank_deficient:
      out.failure = "its known image points (" + std::to_string(out.points) +
                    ") leave the space resection undetermined (collinear points?)";
      break;
    case lsq::Termination::invalid_state:
      out.failure = "a known point falls behind the camera during the space resection";
      break;
    default:
      out.failure = "the space resection did not converge in " +
                    std::to_string(kResectionMaxIterations) + " iterations";
  }
  return out;
}

}  // namespace alidade::models
