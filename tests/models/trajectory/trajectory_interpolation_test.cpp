// Interpolation of a trajectory at an exposure (models/trajectory/): the
// Hermite position against an analytic cubic motion, the linear fallback,
// the attitude along the geodesic (a heading crossing 0/360 deg), the
// velocity, and the lookup's span and gap statuses.
#include "alidade/models/trajectory/trajectory_interpolation.hpp"
#include "alidade/models/trajectory/trajectory_lookup.hpp"

#include "alidade/models/geometry/frames.hpp"
#include "alidade/models/geometry/rotation.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace alidade::models;

namespace {

constexpr double kDeg = std::numbers::pi / 180;
const Geodetic kSite{41.5 * kDeg, 2.0 * kDeg, 1500.0};

// An analytic cubic motion in ECEF about the site: p(t) = p0 + v t + c t^2 + d t^3.
struct CubicMotion {
  Eigen::Vector3d p0 = ecef_from_geodetic(kSite);
  Eigen::Vector3d v{40, -35, 12}, c{0.8, 1.5, -0.7}, d{-0.3, 0.2, 0.25};
  Eigen::Vector3d position(double t) const { return p0 + v * t + c * t * t + d * t * t * t; }
  Eigen::Vector3d velocity(double t) const { return v + 2 * c * t + 3 * d * t * t; }
  TrajectoryEpoch epoch(double t, bool with_velocity) const {
    TrajectoryEpoch e;
    e.t_s = t;
    e.position = geodetic_from_ecef(position(t));
    if (with_velocity)
      e.v_ned_m_s = ecef_from_ned(e.position.lat_rad, e.position.lon_rad).transpose() * velocity(t);
    return e;
  }
};

}  // namespace

TEST_CASE("trajectory interpolation: Hermite reproduces a cubic motion", "[trajectory]") {
  const CubicMotion motion;
  // Epochs 2 s apart, far wider than 200 Hz: a cubic is interpolated exactly,
  // up to the geodetic round trip (1e-9 m) and rounding of ECEF (1e-9 m).
  const TrajectoryEpoch a = motion.epoch(0.0, true), b = motion.epoch(2.0, true);
  for (const double t : {0.0, 0.3, 1.0, 1.7, 2.0}) {
    const ExposureState s = interpolate_epochs(a, b, t);
    CHECK((s.p_ecef_m - motion.position(t)).norm() < 1e-6);
    CHECK((s.v_ecef_m_s - motion.velocity(t)).norm() < 1e-6);
  }
}

TEST_CASE("trajectory interpolation: linear without velocities", "[trajectory]") {
  const CubicMotion motion;
  const TrajectoryEpoch a = motion.epoch(0.0, false), b = motion.epoch(0.005, false);
  const ExposureState s = interpolate_epochs(a, b, 0.0025);
  const Eigen::Vector3d chord = 0.5 * (motion.position(0) + motion.position(0.005));
  CHECK((s.p_ecef_m - chord).norm() < 1e-6);
  // Over 5 ms the chord is within |p''| h^2 / 8 = 4e-5 m of the motion.
  CHECK((s.p_ecef_m - motion.position(0.0025)).norm() < 5e-5);
  const Eigen::Vector3d slope = (motion.position(0.005) - motion.position(0)) / 0.005;
  CHECK((s.v_ecef_m_s - slope).norm() < 1e-4);  // 1e-6 m rounding / 5 ms
}

TEST_CASE("trajectory interpolation: the attitude turns through heading 0/360 on the short arc",
          "[trajectory]") {
  TrajectoryEpoch a, b;
  a.position = b.position = kSite;
  b.t_s = 1.0;
  a.rph_rad = {2 * kDeg, -1 * kDeg, 359 * kDeg};
  b.rph_rad = {2 * kDeg, -1 * kDeg, 1 * kDeg};
  const ExposureState s = interpolate_epochs(a, b, 0.5);
  // A rotation about the local vertical by 2 deg: halfway is heading 0 with
  // roll and pitch kept (interpolating the written angles 359 and 1 would give 180).
  CHECK(std::abs(wrap_angle(s.rph_rad.z())) < 1e-9);
  CHECK(std::abs(s.rph_rad.x() - 2 * kDeg) < 1e-9);
  CHECK(std::abs(s.rph_rad.y() + 1 * kDeg) < 1e-9);
}

TEST_CASE("trajectory interpolation: slerp follows a constant-rate rotation", "[trajectory]") {
  const Eigen::Matrix3d a = rotation_rph({0.1, -0.2, 0.3});
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, -0.5).normalized();
  const auto turn = [&](double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    Eigen::Matrix3d k;
    k << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
    return Eigen::Matrix3d(Eigen::Matrix3d::Identity() + s * k + (1 - c) * k * k);
  };
  const Eigen::Matrix3d b = a * turn(0.4);
  for (const double s : {0.0, 0.25, 0.6, 1.0})
    CHECK((slerp_rotation(a, b, s) - a * turn(0.4 * s)).norm() < 1e-12);
}

TEST_CASE("trajectory lookup: span, gaps and the bracketing epochs", "[trajectory]") {
  const CubicMotion motion;
  std::vector<TrajectoryEpoch> epochs;
  for (const double t : {10.0, 10.005, 10.010, 10.5, 10.505})
    epochs.push_back(motion.epoch(t - 10, true));
  for (std::size_t i = 0; i < epochs.size(); ++i) epochs[i].t_s += 10;
  const EpochTrajectory trajectory("t.txt", epochs);
  CHECK(state_at_time(trajectory, 9.999, 0.1).status == LookupStatus::before_span);
  CHECK(state_at_time(trajectory, 10.506, 0.1).status == LookupStatus::after_span);
  const TrajectoryLookup gap = state_at_time(trajectory, 10.2, 0.1);
  CHECK(gap.status == LookupStatus::in_gap);
  CHECK(gap.before == 2);
  const TrajectoryLookup inside = state_at_time(trajectory, 10.007, 0.1);
  REQUIRE(inside.status == LookupStatus::inside);
  CHECK(inside.before == 1);
  CHECK((inside.state.p_ecef_m - motion.position(0.007)).norm() < 1e-6);
  // The last epoch itself is inside the span, and so is an epoch before a gap.
  CHECK(state_at_time(trajectory, 10.505, 0.1).status == LookupStatus::inside);
  CHECK(state_at_time(trajectory, 10.010, 0.1).status == LookupStatus::inside);
  CHECK(state_at_time(trajectory, 10.2, 0.6).status == LookupStatus::inside);
}
