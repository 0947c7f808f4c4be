// Tests of models/simulation/simulator: the spec's validation, reproducibility, the
// flight geometry, and that the simulated observations are the observation
// models' predictions at the truth (zero residuals without noise, residuals
// of the stated sigma with it), in every frame.
#include "alidade/models/simulation/simulator.hpp"

#include "alidade/models/geometry/frames.hpp"
#include "alidade/models/geometry/rotation.hpp"
#include "alidade/models/problem_builder.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <numbers>

using namespace alidade::models;
namespace lsq = alidade::lsq;

namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kArcmin = kDeg / 60;

Frame frame_of(FrameKind kind) {
  Frame frame;
  frame.kind = kind;
  frame.utm_zone = 31;
  frame.origin_lat = 41.5 * kDeg;
  frame.origin_lon = 2.0 * kDeg;
  frame.origin_h = 300;
  return frame;
}

// Two photo scales, a cross strip, lens distortion and every auxiliary
// parameter non-zero, so each term of each model is exercised.
SimulationSpec rich_spec(FrameKind kind) {
  SimulationSpec spec;
  spec.frame = frame_of(kind);
  spec.camera.k1 = -2.0;  // m^-2: 14 um at the format corner
  spec.camera.p1 = 1e-5;
  spec.flights[0].strips = 2;
  spec.flights[0].photos_per_strip = 5;
  spec.flights[0].cross_strips = 1;
  spec.flights[0].velocity_m_s = {50, 80};
  FlightSpec high;
  high.photo_scale = 10000;
  high.strips = 1;
  high.photos_per_strip = 4;
  spec.flights.push_back(high);
  spec.lever_m_camera = {0.08, -0.03, 1.31};
  spec.boresight_rad = {5 * kArcmin, -1 * kArcmin, 3 * kArcmin};
  spec.sync_s = 0.002;
  spec.gps_drift_scope = DriftScope::strip;
  spec.gps_shift_m = {{0.1, -0.05, 0.2}, {-0.1, 0.02, 0.0}};
  spec.gps_velocity_m_s = {{1e-4, 0, -2e-4}};
  spec.imu_drift_scope = DriftScope::block;
  spec.imu_offset_rad = {{1e-4, -1e-4, 3e-4}};
  spec.imu_rate_rad_s = {{0, 0, 2e-6}};
  spec.datum = {0.3, -0.2, 0.1, 2e-6, 1e-6, -1e-6, 2e-6};
  spec.control_kind = ControlKind::planimetric;
  spec.check_points = 3;
  return spec;
}

// The block with its approximations, camera and mount set to the truth.
Block at_truth(const SimulatedBlock& sim) {
  Block block = sim.block;
  for (size_t i = 0; i < block.photos.size(); ++i) block.photos[i].eo = sim.truth.photo_eo[i];
  for (size_t p = 0; p < block.points.size(); ++p) block.points[p].approx = sim.truth.point_m[p];
  block.cameras[0] = sim.truth.camera;
  block.mounts[0].lever_m_camera = sim.truth.lever_m_camera;
  block.mounts[0].boresight_rad = sim.truth.boresight_rad;
  block.mounts[0].sync_s = sim.truth.sync_s;
  return block;
}

// problem_builder starts drifts and the datum at zero: set them to the truth.
void set_drifts_to_truth(const SimulationTruth& truth, BlockProblem& built) {
  auto set = [&](lsq::BlockId id, const Eigen::Vector3d& v) {
    for (int c = 0; c < 3; ++c) built.problem.values(id)[c] = v[c];
  };
  for (size_t s = 0; s < built.gps_shift.size(); ++s) {
    set(built.gps_shift[s], truth.gps_shift_m[s]);
    set(built.gps_velocity[s], truth.gps_velocity_m_s[s]);
  }
  for (size_t s = 0; s < built.imu_offset.size(); ++s) {
    set(built.imu_offset[s], truth.imu_offset_rad[s]);
    set(built.imu_rate[s], truth.imu_rate_rad_s[s]);
  }
  for (int c = 0; c < 7; ++c) built.problem.values(built.datum)[c] = truth.datum[c];
}

// Largest |residual| and sum of squared whitened residuals per observation kind.
struct ResidualStats {
  std::map<ObservationKind, double> max_abs;
  std::map<ObservationKind, double> whitened_square_sum;
  std::map<ObservationKind, long> components;
};

ResidualStats residuals_at_truth(const SimulatedBlock& sim) {
  BlockProblem built = build_problem(at_truth(sim));
  set_drifts_to_truth(sim.truth, built);
  ResidualStats stats;
  for (lsq::ObservationId i = 0; i < built.problem.observation_count(); ++i) {
    const int m = built.problem.residual_size(i);
    Eigen::VectorXd v(m);
    REQUIRE(built.problem.evaluate(i, v.data(), nullptr));
    const ObservationKind kind = built.source[i].kind;
    stats.max_abs[kind] = std::max(stats.max_abs[kind], v.cwiseAbs().maxCoeff());
    stats.whitened_square_sum[kind] += (built.problem.whitening(i) * v).squaredNorm();
    stats.components[kind] += m;
  }
  return stats;
}

}  // namespace

TEST_CASE("simulator: validate names what is wrong", "[simulator]") {
  SimulationSpec spec;
  CHECK(spec.validate().empty());
  spec.flights[0].forward_overlap = 0.3;
  CHECK_THAT(spec.validate(), Catch::Contains("forward overlap"));
  spec = SimulationSpec{};
  spec.gps_shift_m = {{0.1, 0, 0}};  // a value without a drift scope would be ignored
  CHECK_THAT(spec.validate(), Catch::Contains("GPS drift"));
  spec = SimulationSpec{};
  spec.flights[0].velocity_m_s.clear();
  CHECK_THAT(spec.validate(), Catch::Contains("velocities"));
  spec.flights[0].exposure_interval_s = 8;
  CHECK(spec.validate().empty());
  spec.frame.kind = FrameKind::utm;
  spec.frame.utm_zone = 61;
  CHECK_THAT(spec.validate(), Catch::Contains("utm zone"));
  CHECK_THROWS_AS(simulate(spec), InputError);
}

TEST_CASE("simulator: the same seed gives the same block, another seed other noise",
          "[simulator]") {
  const SimulationSpec spec = rich_spec(FrameKind::utm);
  const SimulatedBlock a = simulate(spec);
  const SimulatedBlock b = simulate(spec);
  REQUIRE(a.block.images.size() == b.block.images.size());
  for (size_t i = 0; i < a.block.images.size(); ++i)
    CHECK(a.block.images[i].xy_m == b.block.images[i].xy_m);
  for (size_t i = 0; i < a.block.gps.size(); ++i)
    CHECK(a.block.gps[i].position_m == b.block.gps[i].position_m);
  SimulationSpec other = spec;
  other.seed = 2;
  CHECK(simulate(other).block.gps[0].position_m != a.block.gps[0].position_m);
}

TEST_CASE("simulator: photos look down with x along the flight direction", "[simulator]") {
  SimulationSpec spec = rich_spec(FrameKind::geocentric);
  spec.tilt_sigma_rad = 0;
  spec.crab_sigma_rad = 0;
  spec.position_jitter_m = 0;
  const SimulatedBlock sim = simulate(spec);
  const auto& photos = sim.block.photos;
  for (size_t i = 0; i + 1 < photos.size(); ++i) {
    if (photos[i].strip != photos[i + 1].strip) continue;
    const auto& eo = sim.truth.photo_eo[i];
    const auto& next = sim.truth.photo_eo[i + 1];
    // geocentric: R(omega, phi, kappa) is relative to local-level ENU.
    const Eigen::Matrix3d r = rotation_opk(Eigen::Vector3d(eo[3], eo[4], eo[5]));
    const Geodetic g = geodetic_from_ecef(Eigen::Vector3d(eo[0], eo[1], eo[2]));
    const Eigen::Vector3d step_enu =
        ecef_from_enu(g.lat_rad, g.lon_rad).transpose() *
        Eigen::Vector3d(next[0] - eo[0], next[1] - eo[1], next[2] - eo[2]);
    // Without tilt the camera z axis is the vertical and x the azimuth of the
    // strip; the straight line of the tangent plane turns against local north
    // by the meridian convergence d tan(lat) / R, 3e-4 rad at d = 2 km, and
    // dips by base / (2 R) = 4e-5 rad: cos(3e-4) = 1 - 4.5e-8.
    CHECK(r(2, 2) > 1 - 1e-12);
    CHECK(r.col(0).dot(step_enu.normalized()) > 1 - 1e-6);
  }
  // Strips at 50 and 80 m/s expose every base / velocity seconds.
  CHECK(sim.truth.strip_velocity_m_s[0] == 50);
  CHECK(sim.truth.strip_velocity_m_s[1] == 80);
  CHECK(sim.truth.exposure_interval_s[0] == Approx(0.4 * 0.23 * 5000 / 50));
  const double dt_s = photos[1].t_s - photos[0].t_s;
  CHECK(dt_s == Approx(sim.truth.exposure_interval_s[0]));
}

TEST_CASE("simulator: without noise every observation is the model's prediction at the truth",
          "[simulator]") {
  for (FrameKind kind : {FrameKind::geocentric, FrameKind::utm, FrameKind::local}) {
    SimulationSpec spec = rich_spec(kind);
    spec.add_noise = false;
    const SimulatedBlock sim = simulate(spec);
    REQUIRE(sim.block.images.size() > 100);
    REQUIRE(sim.block.gps.size() == sim.block.photos.size());
    const ResidualStats stats = residuals_at_truth(sim);
    INFO("frame " << static_cast<int>(kind));
    // Rounding: geocentric coordinates of 6.4e6 m carry 1e-9 m; over a
    // 765 m ray that is 1.2e-12 relative, 2e-13 m on the image (c = 0.153 m).
    CHECK(stats.max_abs.at(ObservationKind::image) < 1e-12);
    // GPS: differences of 6.4e6 m coordinates, a few ulp of 1e-9 m.
    CHECK(stats.max_abs.at(ObservationKind::gps) < 1e-8);
    // IMU: products of rotations, a few ulp of pi.
    CHECK(stats.max_abs.at(ObservationKind::imu) < 1e-13);
    CHECK(stats.max_abs.at(ObservationKind::control) == 0);
  }
}

TEST_CASE("simulator: an Ebner camera's observations are the model's prediction too",
          "[simulator]") {
  SimulationSpec spec = rich_spec(FrameKind::utm);
  spec.add_noise = false;
  spec.camera.calibration = CalibrationModel::ebner;
  spec.camera.ebner = {2e-5, -1e-5, 1e-3, -2e-3, 5e-4, 8e-4, 1e-2, -1e-2, 2e-2, 1e-2, -5e-2, 4e-2};
  const SimulatedBlock sim = simulate(spec);
  // As above: 2e-13 m of rounding; the 12 terms reach tens of um at the corners.
  CHECK(residuals_at_truth(sim).max_abs.at(ObservationKind::image) < 1e-12);
}

TEST_CASE("simulator: with noise the residuals at the truth have the stated sigma", "[simulator]") {
  for (FrameKind kind : {FrameKind::geocentric, FrameKind::utm}) {
    const SimulatedBlock sim = simulate(rich_spec(kind));
    const ResidualStats stats = residuals_at_truth(sim);
    for (ObservationKind k : {ObservationKind::image, ObservationKind::gps, ObservationKind::imu}) {
      const long n = stats.components.at(k);
      const double mean_square = stats.whitened_square_sum.at(k) / static_cast<double>(n);
      // chi-square / n has standard deviation sqrt(2 / n); 5 of them (n >= 87 here).
      INFO("frame " << static_cast<int>(kind) << " kind " << static_cast<int>(k) << " n " << n);
      CHECK(std::abs(mean_square - 1) < 5 * std::sqrt(2.0 / static_cast<double>(n)));
    }
  }
}

TEST_CASE("simulator: the strip-ends pattern measures ties in the end models only", "[simulator]") {
  SimulationSpec spec;
  spec.flights[0].photos_per_strip = 10;
  spec.tie_pattern = TiePattern::strip_ends;
  spec.control_pattern = ControlPattern::none;
  const SimulatedBlock sim = simulate(spec);
  std::vector<int> images_of_photo(sim.block.photos.size(), 0);
  for (const auto& image : sim.block.images) ++images_of_photo[image.photo];
  int in_middle = 0, at_ends = 0;
  for (size_t i = 0; i < sim.block.photos.size(); ++i) {
    const int k = static_cast<int>(i % 10);
    (k < 2 || k >= 8 ? at_ends : in_middle) += images_of_photo[i];
  }
  CHECK(in_middle == 0);
  CHECK(at_ends > 0);
}
