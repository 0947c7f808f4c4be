// The same physical truth simulated in `frame geocentric` and in `frame utm`
// (simulator.hpp: positions, attitudes and noise are physical, each frame
// sees them through its own coordinates) and adjusted in each. The two
// frames' models must describe the same installation: the noise-free GPS and
// IMU observations agree physically, and the adjusted boresight, lever arm and
// ground points agree once brought into one frame.
#include "system/simulated_adjustment.hpp"

#include "alidade/models/geometry/frames.hpp"

#include <catch2/catch.hpp>

#include <map>
#include <numbers>

using namespace alidade;
using namespace alidade::models;

namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kArcmin = kDeg / 60;
constexpr double kArcsec = kDeg / 3600;

SimulationSpec frames_spec(FrameKind kind) {
  SimulationSpec spec;
  spec.seed = 11;
  spec.frame.kind = kind;
  spec.frame.utm_zone = 31;  // the area at 2 deg E lies 1 deg west of the central meridian
  spec.flights[0].strips = 3;
  spec.flights[0].photos_per_strip = 6;
  spec.flights[0].cross_strips = 1;
  spec.lever_given_m_camera = {0, 0, 1.2};
  spec.lever_m_camera = {0.05, -0.02, 1.25};
  spec.boresight_rad = {4 * kArcmin, -2 * kArcmin, 1 * kArcmin};
  return spec;
}

Eigen::Vector3d ecef_of(const Frame& frame, const Eigen::Vector3d& p) {
  if (frame.kind == FrameKind::geocentric) return p;
  const UtmInverse g = geodetic_from_utm({frame.utm_zone, frame.northern}, p.x(), p.y());
  return ecef_from_geodetic({g.lat_rad, g.lon_rad, p.z()});
}

testing::AdjustedBlock adjust_mount(SimulatedBlock& sim) {
  sim.block.estimates.push_back({"mount.m1.lever", std::nullopt, {}});
  sim.block.estimates.push_back({"mount.m1.boresight", std::nullopt, {}});
  return testing::adjust(sim.block);
}

}  // namespace

TEST_CASE("frames: noise-free GPS and IMU observations agree between geocentric and utm",
          "[system][frames]") {
  SimulationSpec geo_spec = frames_spec(FrameKind::geocentric);
  SimulationSpec utm_spec = frames_spec(FrameKind::utm);
  geo_spec.add_noise = utm_spec.add_noise = false;
  const SimulatedBlock geo = simulate(geo_spec);
  const SimulatedBlock utm = simulate(utm_spec);
  REQUIRE(geo.block.photos.size() == utm.block.photos.size());
  double gps_m = 0, imu_rad = 0;
  for (size_t i = 0; i < geo.block.gps.size(); ++i) {
    gps_m = std::max(
        gps_m, (ecef_of(utm.block.frame, utm.block.gps[i].position_m) - geo.block.gps[i].position_m)
                   .norm());
    for (int c = 0; c < 3; ++c)
      imu_rad = std::max(
          imu_rad, std::abs(wrap_angle(utm.block.imu[i].rph_rad[c] - geo.block.imu[i].rph_rad[c])));
  }
  INFO("GPS " << gps_m << " m, IMU " << imu_rad << " rad");
  // The utm models' R(mu) and the IMU chain T^T J J R(mu) are exact up to the
  // anisotropy |h (M - N)| / (2 M N) = 3e-7 at h = 1065 m, lat 41.5 deg
  // (frames.hpp): 4e-7 m over the 1.25 m lever arm, 3e-7 rad in attitude.
  CHECK(gps_m < 1e-5);
  CHECK(imu_rad < 1e-6);
}

TEST_CASE("frames: geocentric and utm adjustments give the same mount and ground points",
          "[system][frames]") {
  SimulatedBlock geo = simulate(frames_spec(FrameKind::geocentric));
  SimulatedBlock utm = simulate(frames_spec(FrameKind::utm));
  const testing::AdjustedBlock a = adjust_mount(geo);
  const testing::AdjustedBlock b = adjust_mount(utm);
  INFO(a.summary.message << " / " << b.summary.message);
  REQUIRE(a.summary.converged());
  REQUIRE(b.summary.converged());
  REQUIRE(a.covariance);
  REQUIRE(b.covariance);
  const lsq::Problem& pa = a.built->problem;
  const lsq::Problem& pb = b.built->problem;

  // Each against its truth first, so that agreement is not agreement in error.
  for (const auto* adjusted : {&a, &b}) {
    const SimulatedBlock& sim = adjusted == &a ? geo : utm;
    for (const auto& e : testing::auxiliary_errors(*adjusted, sim.truth)) {
      INFO(e.name << " error " << e.estimate - e.truth << " sigma " << e.sigma);
      CHECK(std::abs(e.normalised()) < 4);
    }
  }
  // Both frames see the same physical noise, so their estimates differ only by
  // the frames' modelling differences, far below the sigmas (about 2 arcsec
  // for the boresight, 1-2 cm for the lever arm, 1-3 cm for ground points).
  for (int c = 0; c < 3; ++c) {
    const double boresight_rad =
        wrap_angle(pa.values(a.built->boresight[0])[c] - pb.values(b.built->boresight[0])[c]);
    const double lever_m = pa.values(a.built->lever[0])[c] - pb.values(b.built->lever[0])[c];
    INFO("component " << c << ": boresight " << boresight_rad / kArcsec << " arcsec, sigma "
                      << a.sigma(a.built->boresight[0], c) / kArcsec << "; lever " << lever_m
                      << " m, sigma " << a.sigma(a.built->lever[0], c));
    CHECK(std::abs(boresight_rad) < 1 * kArcsec);
    CHECK(std::abs(lever_m) < 0.01);
  }
  std::map<std::string, Eigen::Vector3d> geocentric_points;
  for (size_t p = 0; p < geo.block.points.size(); ++p)
    if (a.built->point[p] >= 0) {
      const auto v = pa.values(a.built->point[p]);
      geocentric_points[geo.block.points[p].id] = Eigen::Vector3d(v[0], v[1], v[2]);
    }
  double largest_m = 0;
  int compared = 0;
  for (size_t p = 0; p < utm.block.points.size(); ++p) {
    const auto found = geocentric_points.find(utm.block.points[p].id);
    if (b.built->point[p] < 0 || found == geocentric_points.end()) continue;
    const auto v = pb.values(b.built->point[p]);
    largest_m = std::max(
        largest_m,
        (ecef_of(utm.block.frame, Eigen::Vector3d(v[0], v[1], v[2])) - found->second).norm());
    ++compared;
  }
  INFO("largest ground point difference " << largest_m << " m over " << compared << " points");
  CHECK(compared > 100);
  CHECK(largest_m < 0.02);
}
