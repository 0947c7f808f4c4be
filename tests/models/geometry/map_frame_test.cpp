// Tests of models/geometry/map_frame: the UTM <-> local Cartesian conversion
// against GeographicLib's command-line tools GeoConvert and CartConvert
// (Debian package geographiclib-tools; skipped with a warning where absent),
// round trips, grid axes and the Jacobian against central differences.
#include "alidade/models/geometry/map_frame.hpp"

#include "alidade/models/geometry/rotation.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <string>

using namespace alidade::models;

namespace {

constexpr double kDeg = std::numbers::pi / 180;
const UtmZone kZone31{31, true};
// Near the western edge of zone 31 (central meridian 3 E): k = 1.0003.
const Geodetic kOrigin{41.6 * kDeg, 1.0 * kDeg, 0.0};

bool have_tool(const char* name) {
  return std::system((std::string("command -v ") + name + " >/dev/null 2>&1").c_str()) == 0;
}

// Runs a shell command with `input` on stdin and returns its stdout.
std::string run_tool(const std::string& command, const std::string& input) {
  const std::string line = "printf '%s\\n' '" + input + "' | " + command;
  std::FILE* pipe = popen(line.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string out;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) out += buffer;
  pclose(pipe);
  return out;
}

// (E, N, h) -> local ENU about kOrigin by the tools: GeoConvert inverts the
// projection, CartConvert -l the local Cartesian frame.
Eigen::Vector3d tools_local_from_utm(const Eigen::Vector3d& p_utm) {
  std::ostringstream utm;
  utm.precision(15);
  utm << "31n " << p_utm(0) << " " << p_utm(1);
  std::istringstream geo(run_tool("GeoConvert -p 10", utm.str()));
  double lat = 0, lon = 0;
  geo >> lat >> lon;
  std::ostringstream in;
  in.precision(17);
  in << lat << " " << lon << " " << p_utm(2);
  std::ostringstream origin;
  origin.precision(17);
  origin << "CartConvert -p 9 -l " << kOrigin.lat_rad / kDeg << " " << kOrigin.lon_rad / kDeg << " "
         << kOrigin.h_m;
  std::istringstream cart(run_tool(origin.str(), in.str()));
  Eigen::Vector3d p;
  cart >> p(0) >> p(1) >> p(2);
  return p;
}

}  // namespace

TEST_CASE("map frame: local coordinates agree with GeoConvert and CartConvert", "[map_frame]") {
  if (!have_tool("GeoConvert") || !have_tool("CartConvert")) {
    WARN("GeoConvert/CartConvert not installed (Debian geographiclib-tools): test skipped");
    return;
  }
  const MapFrame frame(kZone31, kOrigin);
  // A 10 km block at 1:5000-1:60000 flying heights. GeoConvert -p 10 prints
  // lat, lon to 1e-15 deg (1e-10 m); CartConvert -p 9 to 1e-9 m. Tolerance 1e-6 m.
  for (const Eigen::Vector3d& p_utm :
       {Eigen::Vector3d(417000.0, 4606000.0, 250.0), Eigen::Vector3d(422000.0, 4611000.0, 3200.0),
        Eigen::Vector3d(412000.0, 4601000.0, 9500.0)}) {
    const Eigen::Vector3d expected = tools_local_from_utm(p_utm);
    CHECK((frame.local_from_utm(p_utm) - expected).norm() < 1e-6);
  }
}

TEST_CASE("map frame: round trip, physical distances and grid axes", "[map_frame]") {
  const MapFrame frame(kZone31, kOrigin);
  const Eigen::Vector3d p_utm(422000.0, 4611000.0, 3200.0);
  CHECK((frame.utm_from_local(frame.local_from_utm(p_utm)) - p_utm).norm() < 1e-8);

  // A short grid distance d on the ground is d/k physically (k = point scale).
  const Eigen::Vector3d a_utm(422000.0, 4611000.0, 0.0), b_utm(422100.0, 4611000.0, 0.0);
  const double k = geodetic_from_utm(kZone31, 422050.0, 4611000.0).scale;
  const double physical = (frame.local_from_utm(b_utm) - frame.local_from_utm(a_utm)).norm();
  // Curvature over 100 m changes the chord by d^3/(24 R^2) = 1e-12 m; tolerance 1e-7 m.
  CHECK(std::abs(physical - 100.0 / k) < 1e-7);
  CHECK(std::abs(k - 1.0) > 2e-4);  // the test is sensitive to the point scale

  // Grid axes: a rotation; its first column follows grid east (dE at fixed N, h).
  const Eigen::Matrix3d r = frame.local_from_grid_axes(p_utm);
  CHECK((r * r.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-14);
  const Eigen::Vector3d east_utm = p_utm + Eigen::Vector3d(1.0, 0, 0);
  const Eigen::Vector3d east = frame.local_from_utm(east_utm) - frame.local_from_utm(p_utm);
  // Direction of a 1 m step: second-order terms 1 m / R = 1.6e-7; tolerance 1e-6.
  CHECK((east.normalized() - r.col(0)).norm() < 1e-6);
}

TEST_CASE("map frame: Jacobian equals central differences", "[map_frame]") {
  const MapFrame frame(kZone31, kOrigin);
  const Eigen::Vector3d p_local = frame.local_from_utm({422000.0, 4611000.0, 3200.0});
  const Eigen::Matrix3d analytic = frame.utm_wrt_local(p_local);
  Eigen::Matrix3d numeric;
  // Step 1 m: truncation h^2/6 |f'''| ~ 1/(6 R^2) = 4e-15; rounding of E, N
  // (~5e6 m) eps * 5e6 / 2 m = 6e-10. Tolerance 1e-8 (entries are ~1).
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d step = Eigen::Vector3d::Unit(i);
    numeric.col(i) =
        (frame.utm_from_local(p_local + step) - frame.utm_from_local(p_local - step)) / 2;
  }
  CHECK((analytic - numeric).cwiseAbs().maxCoeff() < 1e-8);
}
