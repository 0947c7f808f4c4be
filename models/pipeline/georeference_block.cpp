// Direct georeferencing as a run (see georeference_block.hpp).
#include "alidade/models/pipeline/georeference_block.hpp"

#include "alidade/models/geometry/frames.hpp"
#include "alidade/models/geometry/map_frame_block.hpp"
#include "alidade/models/photogrammetry/direct_georeferencing.hpp"
#include "alidade/models/photogrammetry/georeferencing_precision.hpp"
#include "alidade/models/pipeline/checkpoint_statistics.hpp"
#include "alidade/models/pipeline/component_statistics.hpp"
#include "alidade/models/pipeline/map_frame_result.hpp"
#include "alidade/models/pipeline/result_assembly.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace alidade::models {
namespace {

// The block at the georeferenced state: photos at their GPS/IMU orientation
// (the others keep their approximation and lose their images), every
// intersected point a tie point at its intersection (the images of the
// others left out).
Block georeferenced_block(const Block& block, const DirectGeoreferencing& dg,
                          std::vector<bool>& oriented) {
  Block out = block;
  oriented.assign(block.photos.size(), false);
  for (size_t i = 0; i < block.photos.size(); ++i) {
    if (dg.eo[i]) out.photos[i].eo = *dg.eo[i];
    if (!out.photos[i].eo) out.photos[i].eo = ExteriorOrientation{};
    oriented[i] = dg.eo[i].has_value();
  }
  for (size_t q = 0; q < block.points.size(); ++q) {
    out.points[q].kind = PointKind::tie;
    out.points[q].approx = dg.point_m[q];
  }
  std::erase_if(out.images, [&](const ImageObservation& image) {
    return !oriented[image.photo] || !dg.point_m[image.point];
  });
  return out;
}

// sigma of a parameter component from a covariance diagonal (0 when absent).
double sigma_of(const auto& covariance, int c) {
  return covariance ? std::sqrt(std::max((*covariance)(c, c), 0.0)) : 0.0;
}

// Photo and point parameters as georeferenced, with their propagated sigmas.
void fill_photos_and_points(const Block& project, const Block& state,
                            const GeoreferencingPrecision& precision, AdjustmentResult& result) {
  static const char* const kPhoto[] = {"X", "Y", "Z", "omega", "phi", "kappa"};
  for (size_t i = 0; i < state.photos.size(); ++i) {
    if (!precision.photo[i]) continue;
    for (int c = 0; c < 6; ++c) {
      ParameterResult p{"photo." + state.photos[i].id + "." + kPhoto[c], (*state.photos[i].eo)[c],
                        sigma_of(precision.photo[i], c), ParameterState::free};
      p.given = project.photos[i].eo ? (*project.photos[i].eo)[c] : p.value;
      p.difference = p.value - p.given;
      result.parameters.push_back(p);
    }
  }
  for (size_t q = 0; q < state.points.size(); ++q) {
    if (!precision.point[q]) continue;
    for (int c = 0; c < 3; ++c) {
      ParameterResult p{"point." + state.points[q].id + "." + "XYZ"[c],
                        (*state.points[q].approx)(c), sigma_of(precision.point[q], c),
                        ParameterState::free};
      const auto& given = project.points[q];
      p.given = given.kind == PointKind::tie ? (given.approx ? (*given.approx)(c) : p.value)
                                             : given.given(c);
      p.difference = p.value - p.given;
      result.parameters.push_back(p);
    }
  }
}

// The auxiliary parameters as used: fixed, or weighted with the calibration's sigmas.
void fill_auxiliary(const BlockProblem& built, const Block& block, AdjustmentResult& result) {
  std::unordered_map<std::string, double> carried_sigma;
  if (block.calibration && block.calibration->weighted)
    for (size_t i = 0; i < block.calibration->names.size(); ++i)
      carried_sigma[block.calibration->names[i]] =
          std::sqrt(block.calibration->covariance(Eigen::Index(i), Eigen::Index(i)));
  const lsq::Problem& problem = built.problem;
  for (lsq::BlockId b = 0; b < problem.block_count(); ++b) {
    const bool photo_or_point = std::count(built.photo.begin(), built.photo.end(), b) > 0 ||
                                std::count(built.point.begin(), built.point.end(), b) > 0;
    if (!built.reported[b] || photo_or_point) continue;
    for (int c = 0; c < problem.block_size(b); ++c) {
      ParameterResult p{problem.component_name(b, c), problem.values(b)[c], 0,
                        ParameterState::fixed, true};
      p.given = p.value;
      // A parameter the calibration held fixed (sigma 0) stays fixed.
      if (const auto it = carried_sigma.find(p.name); it != carried_sigma.end() && it->second > 0) {
        p.state = ParameterState::weighted;
        p.sigma = p.prior_sigma = it->second;
      }
      result.parameters.push_back(p);
    }
  }
}

// Given - intersected at the check points, with the predicted sigma in the
// same axes (R: frame axes -> the difference's axes at the point).
void compare_check_points(const Block& state, const DirectGeoreferencing& dg,
                          const GeoreferencingPrecision& precision, AdjustmentResult& result) {
  for (const PointDifference& d : dg.check) {
    CheckpointResult checkpoint{state.points[d.point].id, Eigen::Vector3d::Zero(), d.rays,
                                d.failure};
    if (d.difference_m) checkpoint.difference = *d.difference_m;
    if (const auto& covariance = precision.point[d.point]) {
      Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
      if (state.frame.kind == FrameKind::geocentric) {
        const Geodetic g = geodetic_from_ecef(state.points[d.point].given);
        r = ecef_from_enu(g.lat_rad, g.lon_rad).transpose();
      }
      checkpoint.predicted_sigma = (r * *covariance * r.transpose()).diagonal().cwiseSqrt();
    }
    result.checkpoints.push_back(checkpoint);
  }
}

AdjustmentResult georeference_in_frame(const Block& block, const std::string& project) {
  const DirectGeoreferencing dg = direct_georeferencing(block);
  std::vector<bool> oriented;
  const Block state = georeferenced_block(block, dg, oriented);
  const BlockProblem built = build_problem(state);
  const GeoreferencingPrecision precision = georeferencing_precision(state, built, oriented);
  AdjustmentResult result;
  result.method = "direct georeferencing";
  result.project = project;
  fill_counts(block, result);
  result.summary.termination = lsq::Termination::converged;
  result.summary.message = "direct georeferencing: no adjustment, sigmas propagated a priori";
  result.summary.sigma0 = 1;
  fill_photos_and_points(block, state, precision, result);
  fill_auxiliary(built, state, result);
  compare_check_points(state, dg, precision, result);
  result.block = state;
  result.block.points = block.points;
  for (size_t q = 0; q < block.points.size(); ++q)
    if (dg.point_m[q]) result.block.points[q].approx = dg.point_m[q];
  return result;
}

// The photos' parameters photo.ID.C of the result (in its final axes) and
// their sigmas per component C.
OrientationPrecision orientation_precision(const AdjustmentResult& result) {
  static const char* const kComponents[] = {".X", ".Y", ".Z", ".omega", ".phi", ".kappa"};
  OrientationPrecision out;
  std::array<ComponentAccumulator, 6> sigma;
  for (const ParameterResult& p : result.parameters) {
    if (!p.name.starts_with("photo.")) continue;
    for (std::size_t c = 0; c < sigma.size(); ++c)
      if (p.name.ends_with(kComponents[c])) {
        sigma[c].add(p.sigma);
        out.photos += c == 0;
      }
  }
  for (std::size_t c = 0; c < sigma.size(); ++c) out.sigma[c] = sigma[c].statistics();
  return out;
}

// frame utm (model rigorous): in the Cartesian map frame, the result in UTM.
AdjustmentResult georeference_in_map_frame(const Block& block, const std::string& project) {
  const MapFrame map = block_map_frame(block);
  const Block cartesian = cartesian_block(block, map);
  AdjustmentResult result = georeference_in_frame(cartesian, project);
  std::unordered_map<std::string, const Point*> by_id;
  for (const Point& point : cartesian.points) by_id[point.id] = &point;
  for (CheckpointResult& checkpoint : result.checkpoints) {
    // Sigmas in E N h: sigma_i = sqrt(sum_j J_ij^2 sigma_j^2), as for every
    // UTM sigma (models/pipeline/map_frame_result.hpp).
    const Eigen::Matrix3d j = map.utm_wrt_local(by_id.at(checkpoint.point)->given);
    Eigen::Vector3d& sigma = checkpoint.predicted_sigma;
    sigma = (j.cwiseAbs2() * sigma.cwiseAbs2()).cwiseSqrt();
  }
  utm_result_from_cartesian(map, block, result);
  return result;
}

}  // namespace

AdjustmentResult georeference_block(const Block& block, const std::string& project) {
  const bool map_frame =
      block.frame.kind == FrameKind::utm && block.frame.utm_model == UtmModel::rigorous;
  AdjustmentResult result =
      map_frame ? georeference_in_map_frame(block, project) : georeference_in_frame(block, project);
  result.checkpoint_statistics = checkpoint_statistics(result);
  result.orientation_precision = orientation_precision(result);
  return result;
}

}  // namespace alidade::models
