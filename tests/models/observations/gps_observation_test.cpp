// Tests of models/observations/gps_observation: antenna position in geocentric, utm and local
// frames.
#include "alidade/models/observations/gps_observation.hpp"

#include "alidade/models/geometry/frames.hpp"
#include "alidade/models/geometry/rotation.hpp"
#include "models/jacobian_check.hpp"

#include <GeographicLib/LocalCartesian.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <numbers>
#include <vector>

using namespace alidade::models;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

Frame make_frame(FrameKind kind) {
  Frame f;
  f.kind = kind;
  f.utm_zone = 31;
  return f;
}

// The parameter blocks of one GPS observation, in the model's block order.
struct GpsState {
  std::vector<double> eo, lever, shift, velocity, datum, sync;
  std::vector<std::vector<double>> blocks() const {
    return {eo, lever, shift, velocity, datum, sync};
  }
};

Eigen::Vector3d residual_of(const GpsObservationModel& model, const std::vector<double>& data,
                            const GpsState& s) {
  const auto blocks = s.blocks();
  std::array<const double*, 6> pointers;
  for (int i = 0; i < 6; ++i) pointers[i] = blocks[i].data();
  Eigen::Vector3d r;
  REQUIRE(model.evaluate(data.data(), pointers.data(), r.data(), nullptr));
  return r;
}

// Geodetic position reached from `at` by the local-level offset `enu`
// (GeographicLib's LocalCartesian, independent of the model's T).
Geodetic offset_geodetic(const Geodetic& at, const Eigen::Vector3d& enu) {
  const GeographicLib::LocalCartesian local(at.lat_rad / kDeg, at.lon_rad / kDeg, at.h_m);
  double lat = 0, lon = 0, h = 0;
  local.Reverse(enu(0), enu(1), enu(2), lat, lon, h);
  return {lat * kDeg, lon * kDeg, h};
}

// The state and data of the hand-computed residual (0.001, 0.00201, 0.01) m.
GpsState hand_computed_state() {
  return GpsState{{100, 200, 1000, 0, 0, std::numbers::pi / 2},
                  {1, 0, 0},
                  {0.1, 0, 0},
                  {0, 0.01, 0},
                  {0, 0, 0, 1e-5, 0, 0, 0},
                  {0.001}};
}
std::vector<double> hand_computed_data() {
  return {100.15, 201.1, 1000, 10, 50, 0, 0};
}

// The Jacobian tests' finite-difference steps, tolerances, state and data.
// Steps: position 1 m, angles 1e-5 rad, lever, shift, velocity, datum shift
// 1e-3, datum scale and rotation 1e-6, sync 1e-4 s.
// EO: position columns (entries ~1) carry the rounding of the 6.4e6 m
// terms, 1.4e-9 / 2 m, and a truncation of |a|/R^2 * 1/6 < 1e-13
// (geocentric dT/dX0); angle columns (entries ~|a| = 3.7 m/rad):
// truncation 1e-10/6 * 3.7 = 6e-11, rounding eps * 4 / 2e-5 = 4e-11.
// Tolerance 1e-9 for the whole block (the dT/dX0 term is 1.6e-7 * 3.7 = 6e-7 m/m).
// Lever, shift, velocity, sync enter linearly: rounding only, tolerance 1e-9.
// Datum: scale and rotation multiply 6.4e6 m; rounding 1.4e-9 / 2e-6 =
// 7e-4, truncation 1e-12/6 * 6.4e6 = 1e-6; tolerance 5e-3 (8e-10 relative).
const std::vector<std::vector<double>> kJacobianSteps{{1, 1, 1, 1e-5, 1e-5, 1e-5},
                                                      {1e-3, 1e-3, 1e-3},
                                                      {1e-3, 1e-3, 1e-3},
                                                      {1e-3, 1e-3, 1e-3},
                                                      {1e-3, 1e-3, 1e-3, 1e-6, 1e-6, 1e-6, 1e-6},
                                                      {1e-4}};
const std::vector<double> kJacobianTolerances{1e-9, 1e-9, 1e-9, 1e-9, 5e-3, 1e-9};

GpsState jacobian_state(const Eigen::Vector3d& x0) {
  return GpsState{{x0(0), x0(1), x0(2), 0.02, -0.015, 1.3},
                  {3.0, -1.0, 2.0},
                  {0.05, -0.03, 0.12},
                  {1e-3, 2e-3, -1e-3},
                  {1.0, -2.0, 0.5, 2e-6, 1e-6, -2e-6, 3e-6},
                  {8e-4}};
}

// An antenna position near the projection centre x0; for a partial mask the
// unobserved components hold the approximation (gps_observation.hpp).
std::vector<double> jacobian_data(const Eigen::Vector3d& x0) {
  return {x0(0) + 0.8, x0(1) - 1.1, x0(2) + 2.2, 12.5, 45.0, -52.0, 0.8};
}

}  // namespace

TEST_CASE("gps observation: zero residual at a simulated true state", "[gps_observation]") {
  const Eigen::Vector3d opk(0.02, -0.015, 1.3);
  const Eigen::Vector3d lever(3.0, -1.0, 2.0);  // large horizontal part: pins R(mu)
  const double t_s = 12.5;
  const Eigen::Vector3d velocity_m_s(45.0, -52.0, 0.8);
  const double sync_s = 8e-4;
  const Eigen::Vector3d shift(0.05, -0.03, 0.12), drift(1e-3, 2e-3, -1e-3);

  SECTION("geocentric: antenna from LocalCartesian at the centre, datum transfer applied") {
    const Geodetic centre{41.6 * kDeg, 1.9 * kDeg, 3000.0};
    const Eigen::Vector3d x0 = ecef_from_geodetic(centre);
    const Eigen::Vector3d antenna =
        ecef_from_geodetic(offset_geodetic(centre, rotation_opk(opk) * lever));
    const Eigen::Vector3d dt_shift(1.0, -2.0, 0.5), dt_rot(1e-6, -2e-6, 3e-6);
    const double dt_scale = 2e-6;
    const Eigen::Vector3d observed = dt_shift + (1 + dt_scale) * rotation_opk(dt_rot) * antenna +
                                     shift + drift * t_s + velocity_m_s * sync_s;
    const GpsState s{
        {x0(0), x0(1), x0(2), opk(0), opk(1), opk(2)},
        {lever(0), lever(1), lever(2)},
        {shift(0), shift(1), shift(2)},
        {drift(0), drift(1), drift(2)},
        {dt_shift(0), dt_shift(1), dt_shift(2), dt_scale, dt_rot(0), dt_rot(1), dt_rot(2)},
        {sync_s}};
    const std::vector<double> data{observed(0),     observed(1),     observed(2),    t_s,
                                   velocity_m_s(0), velocity_m_s(1), velocity_m_s(2)};
    // Rounding of 6.4e6 m coordinates: eps * 6.4e6 = 1.4e-9 m a few times over;
    // tolerance 1e-8 m.
    CHECK(residual_of(GpsObservationModel(make_frame(FrameKind::geocentric)), data, s).norm() <
          1e-8);
  }

  SECTION("utm: antenna projected from its geodetic position") {
    // Grid-aligned offset g = R(opk) a; true local-level offset Rz(-gamma) g;
    // antenna geodetic by LocalCartesian, then projected. The model's
    // R(mu) R(opk) a with mu = k R/(R + h) agrees up to the anisotropy of
    // frames.hpp (|h (M - N)|/(2 M N) * 3.2 m = 3e-6 m) and the curvature
    // terms of a 3.7 m offset (|d|^2/(2R) = 1e-6 m); tolerance 2e-5 m. The
    // other choices fail by far: mu = 1 leaves (1 - k R/(R+h)) * 3.2 m = 2.8 mm,
    // mu = k (R+h)/R leaves 5.6 mm.
    const UtmZone zone{31, true};
    const Geodetic centre{41.6 * kDeg, 1.9 * kDeg, 3000.0};
    const UtmProjection pc = utm_from_geodetic(zone, centre.lat_rad, centre.lon_rad);
    const Eigen::Vector3d enu = rotation_z(-pc.convergence_rad) * rotation_opk(opk) * lever;
    const Geodetic antenna = offset_geodetic(centre, enu);
    const UtmProjection a = utm_from_geodetic(zone, antenna.lat_rad, antenna.lon_rad);
    const Eigen::Vector3d observed = Eigen::Vector3d(a.easting_m, a.northing_m, antenna.h_m) +
                                     shift + drift * t_s + velocity_m_s * sync_s;
    const GpsState s{{pc.easting_m, pc.northing_m, centre.h_m, opk(0), opk(1), opk(2)},
                     {lever(0), lever(1), lever(2)},
                     {shift(0), shift(1), shift(2)},
                     {drift(0), drift(1), drift(2)},
                     {0, 0, 0, 0, 0, 0, 0},
                     {sync_s}};
    const std::vector<double> data{observed(0),     observed(1),     observed(2),    t_s,
                                   velocity_m_s(0), velocity_m_s(1), velocity_m_s(2)};
    CHECK(residual_of(GpsObservationModel(make_frame(FrameKind::utm)), data, s).norm() < 2e-5);
  }
}

TEST_CASE("gps observation: hand-computed residual", "[gps_observation]") {
  // Local frame. X0 = (100, 200, 1000), omega = phi = 0, kappa = 90 deg,
  // lever a = (1, 0, 0): R a = (0, 1, 0), X0 + R a = (100, 201, 1000).
  // Datum: scale mu_DT = 1e-5 only: (1 + 1e-5) (100, 201, 1000)
  //   = (100.001, 201.00201, 1000.01).
  // Shift S = (0.1, 0, 0); drift V = (0, 0.01, 0) m/s, t - t0 = 10 s: (0, 0.1, 0).
  // Sync: v = (50, 0, 0) m/s, dt = 0.001 s: (0.05, 0, 0).
  // f = (100.151, 201.10201, 1000.01); observed (100.15, 201.1, 1000)
  // residual = (0.001, 0.00201, 0.01).
  const GpsState s = hand_computed_state();
  const std::vector<double> data = hand_computed_data();
  const Eigen::Vector3d r = residual_of(GpsObservationModel(make_frame(FrameKind::local)), data, s);
  // Rounding of 1000 m coordinates: 1e-13 m; tolerance 1e-11 m.
  CHECK(std::abs(r(0) - 0.001) < 1e-11);
  CHECK(std::abs(r(1) - 0.00201) < 1e-11);
  CHECK(std::abs(r(2) - 0.01) < 1e-11);
}

TEST_CASE("gps observation: Jacobians equal central differences", "[gps_observation]") {
  using alidade::models::test::check_jacobians;
  using alidade::models::test::compare_jacobians;
  SECTION("geocentric") {
    const Eigen::Vector3d x0 = ecef_from_geodetic({41.6 * kDeg, 1.9 * kDeg, 3000.0});
    const auto c =
        compare_jacobians(GpsObservationModel(make_frame(FrameKind::geocentric)), jacobian_data(x0),
                          jacobian_state(x0).blocks(), kJacobianSteps);
    check_jacobians(c, kJacobianTolerances);
  }
  SECTION("utm") {
    const Eigen::Vector3d x0(431000.0, 4605000.0, 3000.0);
    const auto c =
        compare_jacobians(GpsObservationModel(make_frame(FrameKind::utm)), jacobian_data(x0),
                          jacobian_state(x0).blocks(), kJacobianSteps);
    check_jacobians(c, kJacobianTolerances);
  }
  SECTION("local") {
    const Eigen::Vector3d x0(120.0, -340.0, 3000.0);
    const auto c =
        compare_jacobians(GpsObservationModel(make_frame(FrameKind::local)), jacobian_data(x0),
                          jacobian_state(x0).blocks(), kJacobianSteps);
    check_jacobians(c, kJacobianTolerances);
  }
}

TEST_CASE("gps observation: a partial mask keeps the observed rows of the full observation",
          "[gps_observation]") {
  // Same data and state as the hand-computed case: residual (0.001, 0.00201, 0.01).
  const GpsState s = hand_computed_state();
  const std::vector<double> data = hand_computed_data();
  const auto blocks = s.blocks();
  std::array<const double*, 6> pointers;
  for (int i = 0; i < 6; ++i) pointers[i] = blocks[i].data();
  const Frame frame = make_frame(FrameKind::local);

  const auto height = make_gps_observation_model(frame, {false, false, true});
  const auto planimetric = make_gps_observation_model(frame, {true, true, false});
  const auto full = make_gps_observation_model(frame, {true, true, true});
  CHECK(height->residual_size() == 1);
  CHECK(planimetric->residual_size() == 2);
  CHECK(full->residual_size() == 3);
  // All three observed: the model the engine always had (fixed size 3).
  CHECK(dynamic_cast<const GpsObservationModel*>(full.get()) != nullptr);

  double r_height[1], r_planimetric[2];
  REQUIRE(height->evaluate(data.data(), pointers.data(), r_height, nullptr));
  REQUIRE(planimetric->evaluate(data.data(), pointers.data(), r_planimetric, nullptr));
  // The rows are computed by the same expression as the full residual: equal
  // to rounding (1e-13 m); tolerance 1e-11 m as above.
  CHECK(std::abs(r_height[0] - 0.01) < 1e-11);
  CHECK(std::abs(r_planimetric[0] - 0.001) < 1e-11);
  CHECK(std::abs(r_planimetric[1] - 0.00201) < 1e-11);
}

TEST_CASE(
    "gps observation: Jacobians of height-only and planimetric observations equal central "
    "differences",
    "[gps_observation]") {
  using alidade::models::test::check_jacobians;
  using alidade::models::test::compare_jacobians;
  // Steps and tolerances as for the full observation: the rows kept are
  // rows of the full residual, so their truncation and rounding errors are
  // bounded by the same terms.
  const std::array<std::array<bool, 3>, 2> masks{{{false, false, true}, {true, true, false}}};
  const auto check_masks = [&](FrameKind kind, const Eigen::Vector3d& x0) {
    for (const auto& mask : masks) {
      INFO("mask " << mask[0] << mask[1] << mask[2]);
      const auto model = make_gps_observation_model(make_frame(kind), mask);
      check_jacobians(
          compare_jacobians(*model, jacobian_data(x0), jacobian_state(x0).blocks(), kJacobianSteps),
          kJacobianTolerances);
    }
  };
  SECTION("geocentric") {
    check_masks(FrameKind::geocentric, ecef_from_geodetic({41.6 * kDeg, 1.9 * kDeg, 3000.0}));
  }
  SECTION("utm") {
    check_masks(FrameKind::utm, Eigen::Vector3d(431000.0, 4605000.0, 3000.0));
  }
}
