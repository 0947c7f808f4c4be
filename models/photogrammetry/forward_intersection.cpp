// Forward intersection of one point (see forward_intersection.hpp).
#include "alidade/models/photogrammetry/forward_intersection.hpp"

#include "alidade/models/photogrammetry/image_problem.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace alidade::models {

namespace {

// sin of the largest angle between two of the unit directions.
double largest_intersection_sine(const std::vector<ImageRay>& rays) {
  double largest = 0;
  for (size_t i = 0; i < rays.size(); ++i)
    for (size_t j = i + 1; j < rays.size(); ++j)
      largest = std::max(largest, rays[i].direction.cross(rays[j].direction).norm());
  return largest;
}

Eigen::Vector3d ray_intersection(const std::vector<ImageRay>& rays) {
  const Eigen::Vector3d& c1 = rays.front().centre_m;
  Eigen::Matrix3d n = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const auto& ray : rays) {
    const Eigen::Matrix3d across =
        Eigen::Matrix3d::Identity() - ray.direction * ray.direction.transpose();
    n += across;
    b += across * (ray.centre_m - c1);
  }
  return c1 + n.ldlt().solve(b);
}

// The first photo that sees point_m behind its camera.
int photo_behind(const BlockCollinearity& collinearity, const std::vector<int>& used,
                 std::span<const std::optional<ExteriorOrientation>> eo_of_photo,
                 const Eigen::Vector3d& point_m) {
  for (const int image : used) {
    const int photo = collinearity.photo(image);
    if (!collinearity.residual(image, *eo_of_photo[photo], point_m)) return photo;
  }
  return collinearity.photo(used.front());
}

}  // namespace

Intersection intersect_point(const BlockCollinearity& collinearity, std::span<const int> images,
                             std::span<const std::optional<ExteriorOrientation>> eo_of_photo) {
  Intersection out;
  std::vector<int> used;
  std::vector<ImageRay> rays;
  for (const int image : images) {
    const auto& eo = eo_of_photo[collinearity.photo(image)];
    if (!eo) continue;
    used.push_back(image);
    rays.push_back(collinearity.ray(image, *eo));
  }
  out.rays = static_cast<int>(rays.size());
  if (rays.size() < 2) {
    out.failure = "seen in " + std::to_string(rays.size()) +
                  " oriented photo(s); forward intersection needs at least 2";
    return out;
  }
  const double sine = largest_intersection_sine(rays);
  if (sine < std::sin(kMinIntersectionAngle_rad)) {
    out.failure = "its rays are nearly parallel (largest intersection angle " +
                  std::to_string(std::asin(sine) * 180 / std::numbers::pi) + " deg)";
    return out;
  }

  const Eigen::Vector3d start_m = ray_intersection(rays);
  ImageProblem problem(collinearity);
  const int q = collinearity.block().images[used.front()].point;
  const lsq::BlockId point = problem.add_point(q, start_m, /*free=*/true);
  for (const int image : used) {
    const int photo = collinearity.photo(image);
    problem.add_image(image, problem.add_photo(photo, *eo_of_photo[photo], /*free=*/false), point);
  }
  const lsq::SolverSummary summary = problem.adjust(kIntersectionMaxIterations);
  switch (summary.termination) {
    case lsq::Termination::converged: {
      const auto xyz = problem.values(point);
      out.point_m = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
      break;
    }
    case lsq::Termination::rank_deficient:
      out.failure = "its rays leave the forward intersection undetermined";
      break;
    case lsq::Termination::invalid_state:
      out.failure =
          "the intersected point lies behind photo '" +
          collinearity.block().photos[photo_behind(collinearity, used, eo_of_photo, start_m)].id +
          "'";
      break;
    default:
      out.failure = "the forward intersection did not converge in " +
                    std::to_string(kIntersectionMaxIterations) + " iterations";
  }
  return out;
}

}  // namespace alidade::models
