// IMU angle units against the GPS track (see plausibility.hpp). Along a
// strip the camera's x axis, and with it the IMU's heading, follows the
// azimuth of the flight (the direction from one exposure's antenna position
// to the next, clockwise from north): heading - track is the crab angle plus
// the boresight's kappa, about constant over the block. Angles read in the
// wrong unit scale the heading, and the difference then changes with the
// direction of flight (gon read as degrees: 100 and 300 against 90 and 270
// degrees). The check takes the circular spread s = sqrt(-2 ln R), R the
// length of the mean of exp(i (f heading - track)), for the headings as
// read (f = 1) and for the other unit readings f, and rejects the project
// when s(1) exceeds 5 degrees and another f brings it below a third of it.
// It needs four track segments and two directions of flight 60 degrees or
// more apart (one direction cannot tell a unit from a boresight).
#include "alidade/models/checks/plausibility.hpp"
#include "alidade/models/geometry/frames.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace alidade::models {
namespace {

constexpr double kDegree = std::numbers::pi / 180;
constexpr double kLargestSpread_rad = 5 * kDegree;
constexpr double kImprovement = 3;
constexpr std::size_t kFewestSegments = 4;

struct UnitReading {
  double factor;  // true angle = factor * angle as read
  const char* words;
};

constexpr UnitReading kReadings[] = {
    {0.9, "gon read as degrees"},
    {1 / 0.9, "degrees read as gon"},
    {180 / std::numbers::pi, "radians read as degrees"},
    {std::numbers::pi / 180, "degrees read as radians"},
};

struct Segment {
  double heading_rad;  // as read
  double track_rad;    // azimuth of the antenna's way to the next exposure
  const ImuObservation* imu;
};

// East and north of a frame difference at position p.
Eigen::Vector2d east_north(const Frame& frame, const Eigen::Vector3d& p, const Eigen::Vector3d& d) {
  if (frame.kind != FrameKind::geocentric) return d.head<2>();
  const Geodetic g = geodetic_from_ecef(p);
  return (ecef_from_enu(g.lat_rad, g.lon_rad).transpose() * d).head<2>();
}

std::vector<Segment> track_segments(const Block& block) {
  std::vector<const GpsObservation*> gps(block.photos.size(), nullptr);
  std::vector<const ImuObservation*> imu(block.photos.size(), nullptr);
  for (const GpsObservation& g : block.gps)
    if (g.observed[0] && g.observed[1] && g.observed[2])
      gps[static_cast<std::size_t>(g.photo)] = &g;
  for (const ImuObservation& m : block.imu)
    if (m.observed[2]) imu[static_cast<std::size_t>(m.photo)] = &m;
  std::vector<std::size_t> order(block.photos.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const Photo &p = block.photos[a], &q = block.photos[b];
    return p.strip != q.strip ? p.strip < q.strip : p.t_s < q.t_s;
  });
  std::vector<Segment> segments;
  for (std::size_t k = 0; k + 1 < order.size(); ++k) {
    const std::size_t a = order[k], b = order[k + 1];
    if (block.photos[a].strip != block.photos[b].strip || !gps[a] || !gps[b] || !imu[a]) continue;
    const Eigen::Vector2d en =
        east_north(block.frame, gps[a]->position_m, gps[b]->position_m - gps[a]->position_m);
    if (en.norm() < 1.0) continue;
    segments.push_back({imu[a]->rph_rad[2], std::atan2(en.x(), en.y()), imu[a]});
  }
  return segments;
}

double spread_rad(const std::vector<Segment>& segments, double factor) {
  std::complex<double> sum = 0;
  for (const Segment& s : segments) sum += std::polar(1.0, factor * s.heading_rad - s.track_rad);
  const double r = std::abs(sum) / static_cast<double>(segments.size());
  return std::sqrt(-2 * std::log(std::max(r, 1e-300)));
}

bool has_two_directions(const std::vector<Segment>& segments) {
  for (const Segment& s : segments)
    if (std::abs(std::arg(std::polar(1.0, s.track_rad - segments.front().track_rad))) >=
        60 * kDegree)
      return true;
  return false;
}

}  // namespace

void check_imu_heading_units(const Block& block) {
  const std::vector<Segment> segments = track_segments(block);
  if (segments.size() < kFewestSegments || !has_two_directions(segments)) return;
  const double as_read = spread_rad(segments, 1.0);
  if (as_read <= kLargestSpread_rad) return;
  const UnitReading* best = nullptr;
  double best_spread = as_read / kImprovement;
  for (const UnitReading& reading : kReadings)
    if (const double s = spread_rad(segments, reading.factor); s < best_spread) {
      best = &reading;
      best_spread = s;
    }
  if (!best) return;
  char text[512];
  std::snprintf(text, sizeof text,
                "IMU headings do not follow the GPS track: heading - track azimuth spreads %.1f "
                "deg over %zu exposures, but %.1f deg when the IMU angles are %s: the imu "
                "records' angle unit (units angle=) is wrong?",
                as_read / kDegree, segments.size(), best_spread / kDegree, best->words);
  throw InputError(segments.front().imu->where, text);
}

}  // namespace alidade::models
