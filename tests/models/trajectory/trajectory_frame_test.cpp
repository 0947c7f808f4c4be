// Trajectory states in a block's frame (models/trajectory/trajectory_frame.hpp)
// against GeographicLib's command-line tools, run here when installed
// (geographiclib-tools: CartConvert, GeoConvert), and the frame velocity
// against the difference of two such positions.
#include "alidade/models/trajectory/trajectory_frame.hpp"

#include "alidade/models/geometry/frames.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>

using namespace alidade::models;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

// The first line the shell command prints, or nullopt when it fails.
std::optional<std::string> run(const std::string& command) {
  std::FILE* pipe = ::popen((command + " 2>/dev/null").c_str(), "r");
  if (!pipe) return std::nullopt;
  char line[256] = {};
  const bool read = std::fgets(line, sizeof line, pipe) != nullptr;
  const int status = ::pclose(pipe);
  if (!read || status != 0) return std::nullopt;
  return std::string(line);
}

Eigen::Vector3d three_numbers(const std::string& text) {
  std::istringstream in(text);
  Eigen::Vector3d v;
  in >> v.x() >> v.y() >> v.z();
  return v;
}

Frame frame_of(FrameKind kind) {
  Frame frame;
  frame.kind = kind;
  frame.utm_zone = 31;
  frame.origin_lat = 41.5 * kDeg;
  frame.origin_lon = 2.0 * kDeg;
  return frame;
}

const Geodetic kAntenna{41.51 * kDeg, 2.02 * kDeg, 1500.0};

}  // namespace

TEST_CASE("trajectory frame: positions as CartConvert and GeoConvert give them", "[trajectory]") {
  const auto local = run("echo 41.51 2.02 1500 | CartConvert -l 41.5 2.0 0 -p 6");
  const auto ecef = run("echo 41.51 2.02 1500 | CartConvert -p 6");
  const auto utm = run("echo 41.51 2.02 | GeoConvert -u -z 31 -p 4");
  if (!local || !ecef || !utm) {
    WARN("CartConvert or GeoConvert not installed (geographiclib-tools): skipped");
    return;
  }
  const Eigen::Vector3d p = ecef_from_geodetic(kAntenna);
  // The tools print 6 (CartConvert) and 4 (GeoConvert) decimals: bounds of
  // a unit in the last digit.
  CHECK((frame_from_ecef(frame_of(FrameKind::local), p) - three_numbers(*local)).norm() < 2e-6);
  CHECK((frame_from_ecef(frame_of(FrameKind::geocentric), p) - three_numbers(*ecef)).norm() < 2e-6);
  const Eigen::Vector3d en = three_numbers(utm->substr(utm->find(' ') + 1) + " 0");
  const Eigen::Vector3d in_utm = frame_from_ecef(frame_of(FrameKind::utm), p);
  CHECK(std::abs(in_utm.x() - en.x()) < 2e-4);
  CHECK(std::abs(in_utm.y() - en.y()) < 2e-4);
  CHECK(std::abs(in_utm.z() - 1500.0) < 1e-6);
  for (const FrameKind kind : {FrameKind::local, FrameKind::utm, FrameKind::geocentric})
    CHECK((ecef_from_frame(frame_of(kind), frame_from_ecef(frame_of(kind), p)) - p).norm() < 1e-6);
}

TEST_CASE("trajectory frame: the frame velocity is the derivative of the frame position",
          "[trajectory]") {
  const Eigen::Vector3d p = ecef_from_geodetic(kAntenna);
  const Eigen::Vector3d v =
      ecef_from_ned(kAntenna.lat_rad, kAntenna.lon_rad) * Eigen::Vector3d(20, 55, -1.5);
  for (const FrameKind kind : {FrameKind::local, FrameKind::utm, FrameKind::geocentric}) {
    const Frame frame = frame_of(kind);
    // A difference quotient over +-0.5 s: the frame maps curve by 1/R, so it
    // differs from the derivative by |v|^2 dt^2 / (6 R) ~ 1e-4 m/s at most.
    const Eigen::Vector3d quotient =
        (frame_from_ecef(frame, p + 0.5 * v) - frame_from_ecef(frame, p - 0.5 * v));
    CHECK((frame_velocity(frame, p, v) - quotient).norm() < 1e-4);
    CHECK(
        (ecef_velocity(frame, frame_from_ecef(frame, p), frame_velocity(frame, p, v)) - v).norm() <
        1e-6);
  }
}
