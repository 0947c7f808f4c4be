// Tests of models/observations/imu_observation: roll, pitch, heading in geocentric, utm and local
// frames.
#include "alidade/models/observations/imu_observation.hpp"

#include "alidade/models/geometry/frames.hpp"
#include "alidade/models/geometry/rotation.hpp"
#include "models/jacobian_check.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <numbers>
#include <vector>

using namespace alidade::models;

namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kPi = std::numbers::pi;
constexpr std::array<bool, 3> kAll{true, true, true};

Frame make_frame(FrameKind kind) {
  Frame f;
  f.kind = kind;
  f.utm_zone = 31;
  f.origin_lat = 41.5 * kDeg;
  f.origin_lon = 2.0 * kDeg;
  f.origin_h = 0;
  return f;
}

struct ImuState {
  std::vector<double> eo, boresight, offset, rate;
  std::vector<std::vector<double>> blocks() const { return {eo, boresight, offset, rate}; }
};

Eigen::VectorXd residual_of(const ImuObservationModel& model, const std::vector<double>& data,
                            const ImuState& s) {
  const auto blocks = s.blocks();
  std::array<const double*, 4> pointers;
  for (int i = 0; i < 4; ++i) pointers[i] = blocks[i].data();
  Eigen::VectorXd r(model.residual_size());
  REQUIRE(model.evaluate(data.data(), pointers.data(), r.data(), nullptr));
  return r;
}

// Camera attitude relative to local-level ENU that puts the IMU body at the
// roll, pitch, heading `rph` (NED) for boresight `bs`: from
// L = P_ned R D R_mis^T, R = P_ned^T L R_mis D.
Eigen::Matrix3d camera_enu_from_rph(const Eigen::Vector3d& rph, const Eigen::Vector3d& bs) {
  return ned_from_enu().transpose() * rotation_rph(rph) * rotation_opk(bs) *
         camera_from_body_axes();
}

}  // namespace

TEST_CASE("imu observation: zero residual at a simulated true state", "[imu_observation]") {
  const Eigen::Vector3d rph(0.012, -0.021, 2.3);            // true body attitude, NED
  const Eigen::Vector3d bs(0.0013, -0.0005, kPi + 0.0004);  // boresight, IMU mounted backwards
  const Eigen::Vector3d offset(1e-4, -2e-4, 3e-4), rate(1e-6, 2e-6, -5e-6);
  const double t_s = 42.0;
  const Eigen::Vector3d observed = rph + offset + rate * t_s;
  const ImuState base{{0, 0, 0, 0, 0, 0},
                      {bs(0), bs(1), bs(2)},
                      {offset(0), offset(1), offset(2)},
                      {rate(0), rate(1), rate(2)}};

  SECTION("geocentric: attitude relative to local level at the centre") {
    const Eigen::Vector3d opk = opk_from_rotation(camera_enu_from_rph(rph, bs));
    ImuState s = base;
    s.eo = {4.7e6, 1.6e5, 4.2e6, opk(0), opk(1), opk(2)};
    const std::vector<double> data{observed(0), observed(1), observed(2), t_s, 0, 0, 0};
    // Rounding only (eps * a few); tolerance 1e-14 rad.
    CHECK(residual_of(ImuObservationModel(make_frame(FrameKind::geocentric), kAll), data, s)
              .cwiseAbs()
              .maxCoeff() < 1e-14);
    // Any subset: heading only, roll and pitch.
    CHECK(std::abs(residual_of(
              ImuObservationModel(make_frame(FrameKind::geocentric), {false, false, true}), data,
              s)(0)) < 1e-14);
    CHECK(residual_of(ImuObservationModel(make_frame(FrameKind::geocentric), {true, true, false}),
                      data, s)
              .cwiseAbs()
              .maxCoeff() < 1e-14);
  }
  SECTION("utm: grid attitude is the local-level attitude turned by the convergence") {
    // (dE, dN) = k Rz(gamma) (de, dn): a camera attitude relative to the grid
    // is Rz(gamma) R_enu. The paper's chain T^T J J R(mu) is Rz(-gamma) up to
    // the anisotropy of frames.hpp (8e-7 at 2950 m), which enters the angles
    // with the same order; tolerance 3e-6 rad. A wrong sign of gamma would
    // leave 2 |gamma| = 0.025 rad in heading.
    const UtmZone zone{31, true};
    const Geodetic centre{41.6 * kDeg, 1.9 * kDeg, 2950.0};
    const UtmProjection pc = utm_from_geodetic(zone, centre.lat_rad, centre.lon_rad);
    const Eigen::Vector3d opk =
        opk_from_rotation(rotation_z(pc.convergence_rad) * camera_enu_from_rph(rph, bs));
    ImuState s = base;
    s.eo = {pc.easting_m, pc.northing_m, centre.h_m, opk(0), opk(1), opk(2)};
    const std::vector<double> data{observed(0),  observed(1),   observed(2), t_s,
                                   pc.easting_m, pc.northing_m, centre.h_m};
    CHECK(residual_of(ImuObservationModel(make_frame(FrameKind::utm), kAll), data, s)
              .cwiseAbs()
              .maxCoeff() < 3e-6);
  }
  SECTION("local: attitude relative to the tangent plane at the origin") {
    // Photo 8 km from the origin: the local levels differ by 1.3e-3 rad.
    const Frame frame = make_frame(FrameKind::local);
    const Geodetic origin{frame.origin_lat, frame.origin_lon, frame.origin_h};
    const Geodetic photo{41.55 * kDeg, 2.07 * kDeg, 2950.0};
    const Eigen::Vector3d p = local_from_geodetic(origin, photo);
    const Eigen::Matrix3d r_frame = ecef_from_enu(origin.lat_rad, origin.lon_rad).transpose() *
                                    ecef_from_enu(photo.lat_rad, photo.lon_rad) *
                                    camera_enu_from_rph(rph, bs);
    const Eigen::Vector3d opk = opk_from_rotation(r_frame);
    ImuState s = base;
    s.eo = {p(0), p(1), p(2), opk(0), opk(1), opk(2)};
    const std::vector<double> data{observed(0), observed(1), observed(2), t_s, p(0), p(1), p(2)};
    // Rotations only; the photo's latitude from LocalCartesian carries 1e-15 rad.
    // Tolerance 1e-13 rad.
    CHECK(residual_of(ImuObservationModel(frame, kAll), data, s).cwiseAbs().maxCoeff() < 1e-13);
  }
}

TEST_CASE("imu observation: hand-computed residual", "[imu_observation]") {
  const ImuObservationModel model(make_frame(FrameKind::geocentric), kAll);
  // omega = phi = 0, kappa = 0.1, no boresight: R D = [c s 0; s -c 0; 0 0 -1]
  // (c, s of kappa), L = P_ned R D = [s -c 0; c s 0; 0 0 1]:
  // roll = atan2(0, 1) = 0, pitch = asin(0) = 0,
  // heading = atan2(c, s) = pi/2 - 0.1 (camera x, the flight direction, points
  // 0.1 rad north of east). Offset DH0 = 0.01, rate DH1 = 0.001 rad/s, t - t0 = 5 s:
  // heading = pi/2 - 0.1 + 0.015 = pi/2 - 0.085 = 1.4857963267948966.
  // Observed (0.001, -0.002, 1.47): residual (-0.001, 0.002, 0.0157963267948966).
  const ImuState s{{0, 0, 0, 0, 0, 0.1}, {0, 0, 0}, {0, 0, 0.01}, {0, 0, 0.001}};
  const Eigen::VectorXd r = residual_of(model, {0.001, -0.002, 1.47, 5, 0, 0, 0}, s);
  CHECK(r(0) == Approx(-0.001).epsilon(1e-12));
  CHECK(r(1) == Approx(0.002).epsilon(1e-12));
  CHECK(r(2) == Approx(0.0157963267948966).epsilon(1e-12));
  // Observed heading 2 pi lower plus 0.001: the raw difference 2 pi - 0.001
  // wraps to -0.001.
  const ImuObservationModel heading_only(make_frame(FrameKind::geocentric), {false, false, true});
  const Eigen::VectorXd w =
      residual_of(heading_only, {0, 0, kPi / 2 - 0.085 - 2 * kPi + 0.001, 5, 0, 0, 0}, s);
  REQUIRE(w.size() == 1);
  CHECK(w(0) == Approx(-0.001).epsilon(1e-10));
  // omega = 0.02 alone: L = [0 -cos 0.02 sin 0.02; 1 0 0; 0 sin 0.02 cos 0.02]:
  // roll = 0.02 (rotation about the forward axis), heading = pi/2.
  const ImuState roll_state{{0, 0, 0, 0.02, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  const Eigen::VectorXd rr = residual_of(model, {0, 0, 0, 0, 0, 0, 0}, roll_state);
  CHECK(rr(0) == Approx(0.02).epsilon(1e-14));
  CHECK(std::abs(rr(1)) < 1e-16);
  CHECK(rr(2) == Approx(kPi / 2).epsilon(1e-15));
}

TEST_CASE("imu observation: Jacobians equal central differences", "[imu_observation]") {
  using alidade::models::test::check_jacobians;
  using alidade::models::test::compare_jacobians;
  // Steps: EO position 1 m (its columns are zero: A is a constant of the
  // observation), angles and boresight 1e-5 rad, offset 1e-3 rad, rate 1e-4
  // rad/s. Angles and boresight: third derivatives of atan2/asin of products
  // of rotations below 10, truncation 1e-10/6 * 10 = 2e-10; rounding
  // eps * pi / 2e-5 = 4e-11. Offset and rate are linear (rounding only).
  // Tolerance 1e-9 rad per unit.
  const std::vector<std::vector<double>> steps{
      {1, 1, 1, 1e-5, 1e-5, 1e-5}, {1e-5, 1e-5, 1e-5}, {1e-3, 1e-3, 1e-3}, {1e-4, 1e-4, 1e-4}};
  const std::vector<double> tolerances{1e-9, 1e-9, 1e-9, 1e-9};
  const ImuState s{{0, 0, 0, 0.03, -0.02, 2.1},
                   {0.0013, -0.0005, kPi + 0.0004},
                   {1e-4, -2e-4, 3e-4},
                   {1e-6, 2e-6, -5e-6}};
  const auto with_position = [&](const Eigen::Vector3d& p) {
    ImuState t = s;
    t.eo[0] = p(0);
    t.eo[1] = p(1);
    t.eo[2] = p(2);
    return t.blocks();
  };
  const auto data_at = [](const Eigen::Vector3d& p) {
    return std::vector<double>{0.01, -0.02, -0.6, 42.0, p(0), p(1), p(2)};
  };
  for (const std::array<bool, 3>& mask :
       {kAll, std::array<bool, 3>{false, true, true}, std::array<bool, 3>{true, false, false}}) {
    INFO("mask " << mask[0] << mask[1] << mask[2]);
    {
      const Eigen::Vector3d p = ecef_from_geodetic({41.6 * kDeg, 1.9 * kDeg, 3000.0});
      const auto c = compare_jacobians(ImuObservationModel(make_frame(FrameKind::geocentric), mask),
                                       data_at(p), with_position(p), steps);
      check_jacobians(c, tolerances);
    }
    {
      const Eigen::Vector3d p(431000.0, 4605000.0, 3000.0);
      const auto c = compare_jacobians(ImuObservationModel(make_frame(FrameKind::utm), mask),
                                       data_at(p), with_position(p), steps);
      check_jacobians(c, tolerances);
    }
    {
      const Eigen::Vector3d p(5200.0, -3100.0, 3000.0);
      const auto c = compare_jacobians(ImuObservationModel(make_frame(FrameKind::local), mask),
                                       data_at(p), with_position(p), steps);
      check_jacobians(c, tolerances);
    }
  }
}
