// Strips, terrain and candidate points of a simulated block (see flight_plan.hpp).
#include "alidade/models/simulation/flight_plan.hpp"

#include "alidade/models/simulation/random_streams.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace alidade::models::simulation {
namespace {

constexpr double kPi = std::numbers::pi;

}  // namespace

FlightGeometry flight_geometry(const SimulationSpec& spec, const FlightSpec& flight) {
  FlightGeometry g;
  g.height_m =
      flight.flying_height_m > 0 ? flight.flying_height_m : flight.photo_scale * spec.camera.c;
  g.footprint_m = spec.format_m * g.height_m / spec.camera.c;
  g.base_m = (1 - flight.forward_overlap) * g.footprint_m;
  g.strip_spacing_m = (1 - flight.side_overlap) * g.footprint_m;
  g.photos = flight.strip_length_m > 0
                 ? std::max(2, static_cast<int>(std::lround(flight.strip_length_m / g.base_m)) + 1)
                 : flight.photos_per_strip;
  g.along = {std::sin(flight.heading_rad), std::cos(flight.heading_rad)};
  g.across = {std::cos(flight.heading_rad), -std::sin(flight.heading_rad)};
  g.half_along_m = 0.5 * (g.photos - 1) * g.base_m;
  g.half_across_m = 0.5 * (flight.strips - 1) * g.strip_spacing_m;
  return g;
}

std::vector<PlannedStrip> plan_strips(const SimulationSpec& spec) {
  std::vector<PlannedStrip> strips;
  for (size_t f = 0; f < spec.flights.size(); ++f) {
    const FlightSpec& flight = spec.flights[f];
    const FlightGeometry g = flight_geometry(spec, flight);
    const std::string prefix = std::string("f").append(std::to_string(f + 1));
    int order = 0;
    auto add = [&](std::string id, double azimuth_rad, std::vector<Eigen::Vector2d> en_m) {
      PlannedStrip s;
      s.id = std::move(id);
      s.height_m = g.height_m;
      s.speed_m_s = flight.exposure_interval_s > 0
                        ? g.base_m / flight.exposure_interval_s
                        : flight.velocity_m_s[order % flight.velocity_m_s.size()];
      s.interval_s = g.base_m / s.speed_m_s;
      s.azimuth_rad = azimuth_rad;
      s.en_m = std::move(en_m);
      strips.push_back(std::move(s));
      ++order;
    };
    for (int k = 0; k < flight.strips; ++k) {
      const double direction = flight.alternate_directions && k % 2 ? -1 : 1;
      const Eigen::Vector2d offset = (k - 0.5 * (flight.strips - 1)) * g.strip_spacing_m * g.across;
      std::vector<Eigen::Vector2d> en;
      for (int p = 0; p < g.photos; ++p)
        en.push_back(offset + direction * (p - 0.5 * (g.photos - 1)) * g.base_m * g.along);
      add(prefix + "s" + std::to_string(k + 1), flight.heading_rad + (direction < 0 ? kPi : 0),
          std::move(en));
    }
    // Cross strips span the parallel ones plus a base on either side.
    const int cross_photos = static_cast<int>(std::ceil(2 * g.half_across_m / g.base_m)) + 3;
    for (int k = 0; k < flight.cross_strips; ++k) {
      const double direction = flight.alternate_directions && k % 2 ? -1 : 1;
      const double at_m =
          -g.half_along_m + (k + 1) * 2 * g.half_along_m / (flight.cross_strips + 1);
      std::vector<Eigen::Vector2d> en;
      for (int p = 0; p < cross_photos; ++p)
        en.push_back(at_m * g.along +
                     direction * (p - 0.5 * (cross_photos - 1)) * g.base_m * g.across);
      add(prefix + "x" + std::to_string(k + 1),
          flight.heading_rad + kPi / 2 + (direction < 0 ? kPi : 0), std::move(en));
    }
  }
  return strips;
}

double terrain_height_m(const SimulationSpec& spec, const Eigen::Vector2d& en_m) {
  const double w = 2 * kPi / spec.terrain_wavelength_m;
  return spec.terrain_height_m +
         spec.terrain_relief_m * std::sin(w * en_m.x()) * std::cos(w * en_m.y());
}

Geodetic geodetic_of(const SimulationSpec& spec, const Eigen::Vector2d& en_m, double h_m) {
  Geodetic g = geodetic_from_local({spec.area_lat_rad, spec.area_lon_rad, 0},
                                   Eigen::Vector3d(en_m.x(), en_m.y(), 0));
  g.h_m = h_m;
  return g;
}

std::vector<Candidate> plan_points(const SimulationSpec& spec) {
  const FlightGeometry g0 = flight_geometry(spec, spec.flights.front());
  double along_lo = 0, along_hi = 0, across_lo = 0, across_hi = 0;
  for (const FlightSpec& flight : spec.flights) {
    const FlightGeometry g = flight_geometry(spec, flight);
    for (int sa : {-1, 1})
      for (int sc : {-1, 1}) {
        const Eigen::Vector2d corner = sa * (g.half_along_m + g.footprint_m / 2) * g.along +
                                       sc * (g.half_across_m + g.footprint_m / 2) * g.across;
        along_lo = std::min(along_lo, corner.dot(g0.along));
        along_hi = std::max(along_hi, corner.dot(g0.along));
        across_lo = std::min(across_lo, corner.dot(g0.across));
        across_hi = std::max(across_hi, corner.dot(g0.across));
      }
  }
  std::vector<Candidate> out;
  auto grid = [&](PointKind kind, double spacing_m, double a_lo, double a_hi, double c_lo,
                  double c_hi) {
    const int na = static_cast<int>(std::floor((a_hi - a_lo) / spacing_m + 1e-9)) + 1;
    const int nc = static_cast<int>(std::floor((c_hi - c_lo) / spacing_m + 1e-9)) + 1;
    const double a0 = 0.5 * (a_lo + a_hi) - 0.5 * (na - 1) * spacing_m;
    const double c0 = 0.5 * (c_lo + c_hi) - 0.5 * (nc - 1) * spacing_m;
    for (int i = 0; i < na; ++i)
      for (int k = 0; k < nc; ++k)
        out.push_back({kind, (a0 + i * spacing_m) * g0.along + (c0 + k * spacing_m) * g0.across});
  };
  const double tie_spacing_m = spec.tie_spacing_m > 0 ? spec.tie_spacing_m : g0.base_m / 2;
  grid(PointKind::tie, tie_spacing_m, along_lo, along_hi, across_lo, across_hi);

  const double along_c = std::max(g0.half_along_m - g0.base_m / 2, g0.base_m / 4);
  const double across_c = std::max(g0.half_across_m, g0.footprint_m / 4);
  if (spec.control_pattern == ControlPattern::corners) {
    for (int sa : {-1, 1})
      for (int sc : {-1, 1})
        out.push_back({PointKind::control, sa * along_c * g0.along + sc * across_c * g0.across});
  } else if (spec.control_pattern == ControlPattern::grid) {
    const double spacing_m = spec.control_spacing_m > 0 ? spec.control_spacing_m : 2 * g0.base_m;
    grid(PointKind::control, spacing_m, -along_c, along_c, -across_c, across_c);
  }
  Random layout(spec.seed, Stream::layout);
  for (int k = 0; k < spec.check_points; ++k) {
    const double a = layout.uniform(-along_c, along_c);
    const double c = layout.uniform(-across_c, across_c);
    out.push_back({PointKind::check, a * g0.along + c * g0.across});
  }
  return out;
}

double ground_reach_m(const SimulationSpec& spec, double clearance_m, double tilt_rad) {
  const double corner_rad = std::atan(std::sqrt(0.5) * spec.format_m / spec.camera.c);
  const double ray_rad = corner_rad + tilt_rad;
  if (ray_rad >= 80 * kSimulatorDegree) return std::numeric_limits<double>::infinity();
  return 1.2 * std::max(clearance_m, 0.0) * std::tan(ray_rad) + 50;
}

}  // namespace alidade::models::simulation
