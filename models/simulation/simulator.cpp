// Synthetic blocks with their truth; see simulator.hpp.
#include "alidade/models/simulation/simulator.hpp"

#include "alidade/models/drift_reference.hpp"
#include "alidade/models/geometry/frames.hpp"
#include "alidade/models/geometry/rotation.hpp"
#include "alidade/models/observations/gps_observation.hpp"
#include "alidade/models/observations/image_observation.hpp"
#include "alidade/models/observations/imu_observation.hpp"
#include "alidade/models/simulation/candidate_grid.hpp"
#include "alidade/models/simulation/flight_plan.hpp"
#include "alidade/models/simulation/random_streams.hpp"
#include "alidade/models/simulation/simulated_frames.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

namespace alidade::models {
namespace {

using simulation::attitude_axes_from_enu;
using simulation::Candidate;
using simulation::CandidateGrid;
using simulation::flight_geometry;
using simulation::frame_from_geodetic;
using simulation::frame_wrt_enu;
using simulation::geodetic_of;
using simulation::ground_reach_m;
using simulation::image_pair_normal;
using simulation::plan_points;
using simulation::plan_strips;
using simulation::PlannedStrip;
using simulation::Random;
using simulation::Stream;
using simulation::terrain_height_m;

constexpr double kPi = std::numbers::pi;

// ---- predictions through the observation models ---------------------------

std::vector<double> camera_block(const Camera& camera) {
  std::vector<double> v{camera.c, camera.x0, camera.y0};
  if (camera.calibration == CalibrationModel::brown)
    v.insert(v.end(), {camera.k1, camera.k2, camera.k3, camera.p1, camera.p2});
  else
    v.insert(v.end(), camera.ebner.begin(), camera.ebner.end());
  return v;
}

// The image point (x, y) with zero collinearity residual. The correction
// dx, dy is evaluated at the measured point, so x = x0 + dx(x) - c u_x/u_z is
// a fixed point: iterate x <- x + residual(x) (a contraction: |d dx / dx| is
// of the order k1 r^2 << 1) until the residual is below 1e-14 m.
bool predict_image(const lsq::ObservationModel& model, const std::array<double, 6>& eo,
                   const Eigen::Vector3d& point_m, const std::vector<double>& camera,
                   Eigen::Vector2d& xy_m) {
  const double* blocks[3] = {eo.data(), point_m.data(), camera.data()};
  xy_m.setZero();
  for (int iteration = 0; iteration < 50; ++iteration) {
    Eigen::Vector2d residual;
    const ImageObservationData data{.xy_m = xy_m};
    if (!model.evaluate(data.to_array().data(), blocks, residual.data(), nullptr)) return false;
    if (residual.norm() < 1e-14) return true;
    xy_m += residual;
  }
  return false;
}

std::vector<Eigen::Vector3d> per_scope(DriftScope scope, const std::vector<Eigen::Vector3d>& list,
                                       size_t strips) {
  const size_t count = scope == DriftScope::strip ? strips : 1;
  std::vector<Eigen::Vector3d> out(count, Eigen::Vector3d::Zero());
  if (scope == DriftScope::none || list.empty()) return out;
  for (size_t s = 0; s < count; ++s) out[s] = list[s % list.size()];
  return out;
}

// ---- the steps of simulate() ------------------------------------------------

// What the later steps need of a photo beyond the block and the truth.
struct PhotoGeometry {
  Eigen::Matrix3d frame_wrt_enu;  // J at the projection centre
  Eigen::Vector2d nadir_en_m;     // in the tangent plane
  double reach_m = 0;             // ground_reach_m of the photo
  bool strip_end = false;         // among the first two or the last two of its strip
};

// The block's frame, sigmas, camera and mount (the given values) and the
// truth of the sensors.
void set_up_sensors(const SimulationSpec& spec, SimulatedBlock& out) {
  Block& block = out.block;
  SimulationTruth& truth = out.truth;
  block.title = spec.title;
  block.frame = spec.frame;
  // The simulated UTM truth is that of the plane model (docs/map-frames.md).
  block.frame.utm_model = UtmModel::plane;
  block.sigmas = {Eigen::Vector2d::Constant(spec.image_sigma_m),
                  Eigen::Vector3d::Constant(spec.gps_sigma_m),
                  Eigen::Vector3d::Constant(spec.imu_sigma_rad),
                  Eigen::Vector3d::Constant(spec.control_sigma_m),
                  {}};  // no `sigma` record: the spec's values
  truth.camera = spec.camera;
  Camera given_camera = spec.camera_given.id.empty() ? spec.camera : spec.camera_given;
  given_camera.id = spec.camera.id.empty() ? "cam" : spec.camera.id;
  block.cameras.push_back(given_camera);
  Mount mount;
  mount.id = "m1";
  mount.camera = 0;
  mount.lever_m_camera = spec.lever_given_m_camera;
  mount.boresight_rad = spec.boresight_given_rad;
  block.mounts.push_back(mount);
  truth.lever_m_camera = spec.lever_m_camera;
  truth.boresight_rad = spec.boresight_rad;
  truth.sync_s = spec.sync_s;
  truth.datum = spec.datum;
}

// Photo p of a planned strip: the nominal position plus the aircraft's
// motion, the physical attitude in ENU, both expressed in the frame, and the
// true antenna velocity.
PhotoGeometry expose(const SimulationSpec& spec, const PlannedStrip& planned, int p, Random& motion,
                     Photo& photo, SimulationTruth& truth) {
  const Eigen::Vector3d jitter = motion.normal3(spec.position_jitter_m);
  const double omega = motion.normal(spec.tilt_sigma_rad);
  const double phi = motion.normal(spec.tilt_sigma_rad);
  const double crab = motion.normal(spec.crab_sigma_rad);
  const Eigen::Vector2d en = planned.en_m[p] + jitter.head<2>();
  const Geodetic g = geodetic_of(spec, en, spec.terrain_height_m + planned.height_m + jitter.z());
  const Eigen::Matrix3d r_enu =
      rotation_opk(Eigen::Vector3d(omega, phi, kPi / 2 - planned.azimuth_rad + crab));
  const Eigen::Matrix3d j = frame_wrt_enu(spec.frame, g);
  const Eigen::Vector3d x0 = frame_from_geodetic(spec.frame, g);
  const Eigen::Vector3d opk = opk_from_rotation(attitude_axes_from_enu(spec.frame, j) * r_enu);
  truth.photo_eo.push_back({x0.x(), x0.y(), x0.z(), opk.x(), opk.y(), opk.z()});
  photo.velocity_m_s = j * Eigen::Vector3d(planned.speed_m_s * std::sin(planned.azimuth_rad),
                                           planned.speed_m_s * std::cos(planned.azimuth_rad), 0);
  PhotoGeometry geometry;
  geometry.frame_wrt_enu = j;
  geometry.nadir_en_m = en;
  geometry.reach_m = ground_reach_m(spec, planned.height_m + jitter.z() + spec.terrain_relief_m,
                                    std::abs(omega) + std::abs(phi));
  const int photos = static_cast<int>(planned.en_m.size());
  geometry.strip_end = p < 2 || p >= photos - 2;
  return geometry;
}

// Layout, physical truth and frame of every photo, strip after strip in
// flight order, with the exposure times and the strips' reference times.
std::vector<PhotoGeometry> fly_strips(const SimulationSpec& spec, SimulatedBlock& out) {
  const std::vector<PlannedStrip> plan = plan_strips(spec);
  Random motion(spec.seed, Stream::motion);
  std::vector<PhotoGeometry> geometry;
  double clock_s = 0;
  for (size_t s = 0; s < plan.size(); ++s) {
    const PlannedStrip& planned = plan[s];
    Strip strip;
    strip.id = planned.id;
    strip.t0_mode = StripT0::mean;
    for (size_t p = 0; p < planned.en_m.size(); ++p) {
      Photo photo;
      photo.id = planned.id + "_" + (p < 9 ? "0" : "") + std::to_string(p + 1);
      photo.mount = 0;
      photo.strip = static_cast<int>(s);
      photo.t_s = clock_s + p * planned.interval_s;
      geometry.push_back(expose(spec, planned, static_cast<int>(p), motion, photo, out.truth));
      out.block.photos.push_back(std::move(photo));
    }
    clock_s += (planned.en_m.size() - 1) * planned.interval_s + spec.strip_gap_s;
    out.block.strips.push_back(strip);
    out.truth.strip_velocity_m_s.push_back(planned.speed_m_s);
    out.truth.exposure_interval_s.push_back(planned.interval_s);
  }
  resolve_strip_reference_times(out.block);
  return geometry;
}

// Photo::eo: the truth plus the approximation perturbation.
void perturb_photo_approximations(const SimulationSpec& spec, Random& approx, SimulatedBlock& out) {
  for (size_t i = 0; i < out.block.photos.size(); ++i) {
    std::array<double, 6> eo = out.truth.photo_eo[i];
    for (int c = 0; c < 3; ++c) eo[c] += approx.normal(spec.approx_position_sigma_m);
    for (int c = 3; c < 6; ++c) eo[c] += approx.normal(spec.approx_angle_sigma_rad);
    out.block.photos[i].eo = eo;
  }
}

// Drift truth per scope, and the block's drift scopes with nothing estimated.
void set_drift_truth(const SimulationSpec& spec, SimulatedBlock& out) {
  const size_t strips = out.block.strips.size();
  SimulationTruth& truth = out.truth;
  truth.gps_shift_m = per_scope(spec.gps_drift_scope, spec.gps_shift_m, strips);
  truth.gps_velocity_m_s = per_scope(spec.gps_drift_scope, spec.gps_velocity_m_s, strips);
  truth.imu_offset_rad = per_scope(spec.imu_drift_scope, spec.imu_offset_rad, strips);
  truth.imu_rate_rad_s = per_scope(spec.imu_drift_scope, spec.imu_rate_rad_s, strips);
  out.block.gps_drift.scope = spec.gps_drift_scope;
  out.block.imu_drift.scope = spec.imu_drift_scope;
}

// Per candidate point: truth, approximation and given coordinates.
struct GroundPoints {
  std::vector<Eigen::Vector3d> true_m, approx_m, given_m;
};

// Points on the terrain, their approximations (after the photos' in the
// approximation stream) and, for control points, the given coordinates with
// the control noise (ENU, mapped through J).
GroundPoints place_points(const SimulationSpec& spec, const std::vector<Candidate>& candidates,
                          Random& approx) {
  const double noise = spec.add_noise ? 1.0 : 0.0;
  Random control_noise(spec.seed, Stream::control);
  GroundPoints points;
  for (const Candidate& candidate : candidates) {
    const Geodetic g = geodetic_of(spec, candidate.en_m, terrain_height_m(spec, candidate.en_m));
    const Eigen::Vector3d p = frame_from_geodetic(spec.frame, g);
    points.true_m.push_back(p);
    points.approx_m.push_back(p + approx.normal3(spec.approx_point_sigma_m));
    const Eigen::Vector3d n_enu = control_noise.normal3(noise * spec.control_sigma_m);
    points.given_m.push_back(candidate.kind == PointKind::control
                                 ? Eigen::Vector3d(p + frame_wrt_enu(spec.frame, g) * n_enu)
                                 : p);
  }
  return points;
}

std::unique_ptr<lsq::ObservationModel> make_image_model(const SimulationSpec& spec) {
  if (spec.camera.calibration == CalibrationModel::brown)
    return std::make_unique<ImageObservationModel<BrownCalibration>>(spec.frame,
                                                                     BrownCalibration{});
  return std::make_unique<ImageObservationModel<EbnerCalibration>>(
      spec.frame, EbnerCalibration{spec.camera.ebner_base});
}

// Image observations, per candidate: every photo against the candidates
// within its ground reach, with the noise of the pair (image_pair_normal).
std::vector<std::vector<ImageObservation>> observe_images(const SimulationSpec& spec,
                                                          const std::vector<Candidate>& candidates,
                                                          const GroundPoints& points,
                                                          const std::vector<PhotoGeometry>& photos,
                                                          const SimulationTruth& truth) {
  const double noise = spec.add_noise ? 1.0 : 0.0;
  const std::unique_ptr<lsq::ObservationModel> image_model = make_image_model(spec);
  const std::vector<double> camera = camera_block(spec.camera);
  const double half_format_m = 0.95 * spec.format_m / 2;  // keep clear of the format edge
  double smallest_footprint_m = std::numeric_limits<double>::infinity();
  for (const FlightSpec& flight : spec.flights)
    smallest_footprint_m =
        std::min(smallest_footprint_m, flight_geometry(spec, flight).footprint_m);
  const CandidateGrid grid(candidates, smallest_footprint_m / 4);
  std::vector<std::vector<ImageObservation>> images_of(candidates.size());
  std::vector<std::size_t> near;
  for (size_t i = 0; i < photos.size(); ++i) {
    grid.within(candidates, photos[i].nadir_en_m, photos[i].reach_m, near);
    for (const size_t k : near) {
      if (spec.tie_pattern == TiePattern::strip_ends && candidates[k].kind == PointKind::tie &&
          !photos[i].strip_end)
        continue;
      Eigen::Vector2d xy;
      if (!predict_image(*image_model, truth.photo_eo[i], points.true_m[k], camera, xy)) continue;
      if (std::abs(xy.x()) > half_format_m || std::abs(xy.y()) > half_format_m) continue;
      ImageObservation image;
      image.photo = static_cast<int>(i);
      image.xy_m = xy + noise * spec.image_sigma_m * image_pair_normal(spec.seed, i, k);
      images_of[k].push_back(image);
    }
  }
  return images_of;
}

// The candidates seen in at least two photos become the block's points, with
// their image observations. Identifiers number the candidates, seen or not,
// so that blocks simulated in different frames name the same ground point
// alike.
void keep_seen_points(const SimulationSpec& spec, const std::vector<Candidate>& candidates,
                      const GroundPoints& points,
                      const std::vector<std::vector<ImageObservation>>& images_of,
                      SimulatedBlock& out) {
  Block& block = out.block;
  int counters[3] = {0, 0, 0};
  const char* prefixes[3] = {"t", "c", "k"};
  for (size_t k = 0; k < candidates.size(); ++k) {
    const int kind = static_cast<int>(candidates[k].kind);
    const std::string id = prefixes[kind] + std::to_string(++counters[kind]);
    if (images_of[k].size() < 2) continue;  // a point needs two rays
    Point point;
    point.id = id;
    point.kind = candidates[k].kind;
    if (point.kind != PointKind::check) point.approx = points.approx_m[k];
    if (point.kind == PointKind::control) {
      const bool plan = spec.control_kind != ControlKind::height;
      const bool height = spec.control_kind != ControlKind::planimetric;
      point.observed = {plan, plan, height};
    } else if (point.kind == PointKind::check) {
      point.observed = {true, true, true};
    }
    for (int c = 0; c < 3; ++c) point.given[c] = point.observed[c] ? points.given_m[k][c] : 0.0;
    const int index = static_cast<int>(block.points.size());
    for (ImageObservation image : images_of[k]) {
      image.point = index;
      block.images.push_back(image);
    }
    block.points.push_back(std::move(point));
    out.truth.point_m.push_back(points.true_m[k]);
  }
}

// GPS: f = observed + residual(observed); in utm the lever-arm scale mu is
// evaluated at the observed position, so two passes settle it (its change
// over the lever arm is < 1e-8 of a metre-long lever).
void observe_gps(const SimulationSpec& spec, const std::vector<PhotoGeometry>& photos,
                 const DriftReference& drift, SimulatedBlock& out) {
  const double noise = spec.add_noise ? 1.0 : 0.0;
  const SimulationTruth& truth = out.truth;
  const GpsObservationModel gps_model(spec.frame);
  Random gps_noise(spec.seed, Stream::gps);
  const double sync_block[1] = {spec.sync_s};
  for (size_t i = 0; i < photos.size(); ++i) {
    const Photo& photo = out.block.photos[i];
    const int s = drift.scope_index(spec.gps_drift_scope, photo, photo.where);
    const double* blocks[6] = {truth.photo_eo[i].data(),    spec.lever_m_camera.data(),
                               truth.gps_shift_m[s].data(), truth.gps_velocity_m_s[s].data(),
                               spec.datum.data(),           sync_block};
    GpsObservationData data{.antenna_m = Eigen::Vector3d(truth.photo_eo[i][0], truth.photo_eo[i][1],
                                                         truth.photo_eo[i][2]),
                            .elapsed_s = drift.elapsed_s(spec.gps_drift_scope, photo),
                            .velocity_m_s = *photo.velocity_m_s};
    for (int pass = 0; pass < 3; ++pass) {
      Eigen::Vector3d residual;
      gps_model.evaluate(data.to_array().data(), blocks, residual.data(), nullptr);
      data.antenna_m += residual;
    }
    GpsObservation gps;
    gps.photo = static_cast<int>(i);
    gps.position_m =
        data.antenna_m + photos[i].frame_wrt_enu * gps_noise.normal3(noise * spec.gps_sigma_m);
    out.block.gps.push_back(gps);
  }
}

// IMU: the observed angles set to zero make the residual the prediction;
// p_ref is what problem_builder passes (the GPS observation, else the
// approximate projection centre).
void observe_imu(const SimulationSpec& spec, const DriftReference& drift, SimulatedBlock& out) {
  const double noise = spec.add_noise ? 1.0 : 0.0;
  const SimulationTruth& truth = out.truth;
  Block& block = out.block;
  const ImuObservationModel imu_model(spec.frame, {true, true, true});
  Random imu_noise(spec.seed, Stream::imu);
  for (size_t i = 0; i < block.photos.size(); ++i) {
    const Photo& photo = block.photos[i];
    const int s = drift.scope_index(spec.imu_drift_scope, photo, photo.where);
    const double* blocks[4] = {truth.photo_eo[i].data(), spec.boresight_rad.data(),
                               truth.imu_offset_rad[s].data(), truth.imu_rate_rad_s[s].data()};
    const Eigen::Vector3d p_ref =
        spec.with_gps ? block.gps[i].position_m
                      : Eigen::Vector3d((*photo.eo)[0], (*photo.eo)[1], (*photo.eo)[2]);
    const ImuObservationData data{.rph_rad = Eigen::Vector3d::Zero(),
                                  .elapsed_s = drift.elapsed_s(spec.imu_drift_scope, photo),
                                  .reference_m = p_ref};
    Eigen::Vector3d rph;
    imu_model.evaluate(data.to_array().data(), blocks, rph.data(), nullptr);
    const Eigen::Vector3d e = imu_noise.normal3(noise * spec.imu_sigma_rad);
    ImuObservation imu;
    imu.photo = static_cast<int>(i);
    for (int c = 0; c < 3; ++c) imu.rph_rad[c] = wrap_angle(rph[c] + e[c]);
    block.imu.push_back(imu);
  }
}

}  // namespace

// docs/simulation.md, "How a block is made": layout, physical truth and
// frame of the photos, their approximations, the points, then the
// observations. Each random stream is drawn in the order of its photos or
// candidates.
SimulatedBlock simulate(const SimulationSpec& spec) {
  if (const std::string wrong = spec.validate(); !wrong.empty())
    throw InputError({}, "simulation spec: " + wrong);
  SimulatedBlock out;
  set_up_sensors(spec, out);
  const std::vector<PhotoGeometry> photos = fly_strips(spec, out);
  Random approx(spec.seed, Stream::approx);
  perturb_photo_approximations(spec, approx, out);
  set_drift_truth(spec, out);
  const std::vector<Candidate> candidates = plan_points(spec);
  const GroundPoints points = place_points(spec, candidates, approx);
  keep_seen_points(spec, candidates, points,
                   observe_images(spec, candidates, points, photos, out.truth), out);
  const DriftReference drift(out.block);
  if (spec.with_gps) observe_gps(spec, photos, drift, out);
  if (spec.with_imu) observe_imu(spec, drift, out);
  return out;
}

}  // namespace alidade::models
