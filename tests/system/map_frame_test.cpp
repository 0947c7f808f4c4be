// The mapping-frame problem: one physical truth, simulated in `frame
// geocentric` and converted to UTM outside alidade by GeographicLib's
// command-line tools (CartConvert: ECEF -> latitude, longitude, h;
// GeoConvert: -> zone 31N E, N and the meridian convergence; Debian package
// geographiclib-tools, the test is skipped with a warning where they are
// absent): GPS antenna positions, control and check points in E N h, IMU
// attitudes unchanged, photo and point approximations converted. A
// calibration block at 1:5000 and 1:10000 at latitude 41.6, longitude 1.5
// (1.5 deg west of the central meridian, point scale k = 0.99979), and the
// same at 1:60000 and 1:30000.
//
// Adjusted in frame utm (rigorous) it must give the geocentric answer; the
// plane model (frame utm model=plane) must not: it absorbs the point scale
// and the earth curvature into the principal distance and the lever arm.
#include "alidade/models/geometry/rotation.hpp"
#include "alidade/models/pipeline/adjust_block.hpp"
#include "alidade/models/simulation/simulator.hpp"
#include "system/calibration_spec.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

using namespace alidade::models;

namespace {

using alidade::testing::kArcmin;
using alidade::testing::kArcsec;
using alidade::testing::kDeg;

bool have_tools() {
  return std::system(
             "command -v CartConvert >/dev/null 2>&1 && "
             "command -v GeoConvert >/dev/null 2>&1") == 0;
}

// Runs `command` with `lines` on stdin; returns its output lines.
std::vector<std::string> run_tool(const std::string& command,
                                  const std::vector<std::string>& lines) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string stem = "alidade_map_frame_" + std::to_string(::getpid());
  const auto in = dir / (stem + ".in"), out = dir / (stem + ".out");
  {
    std::ofstream file(in);
    for (const auto& line : lines) file << line << '\n';
  }
  REQUIRE(std::system((command + " < " + in.string() + " > " + out.string()).c_str()) == 0);
  std::ifstream file(out);
  std::vector<std::string> result;
  for (std::string line; std::getline(file, line);) result.push_back(line);
  std::filesystem::remove(in);
  std::filesystem::remove(out);
  REQUIRE(result.size() == lines.size());
  return result;
}

std::string join(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s.precision(17);
  s << p(0) << ' ' << p(1) << ' ' << p(2);
  return s.str();
}

struct UtmByTools {
  Eigen::Vector3d enh_m;
  double convergence_rad = 0;
  double scale = 1;  // point scale k
};

// ECEF -> (E, N, h) in zone 31N and the convergence, by CartConvert and GeoConvert.
std::vector<UtmByTools> utm_by_tools(const std::vector<Eigen::Vector3d>& ecef) {
  std::vector<std::string> lines;
  for (const auto& p : ecef) lines.push_back(join(p));
  const auto geodetic = run_tool("CartConvert -r -p 10", lines);
  std::vector<std::string> lat_lon;
  std::vector<double> heights;
  for (const auto& line : geodetic) {
    std::istringstream s(line);
    std::string lat, lon;
    double h = 0;
    s >> lat >> lon >> h;
    lat_lon.push_back(lat + ' ' + lon);
    heights.push_back(h);
  }
  const auto grid = run_tool("GeoConvert -u -z 31n -p 7", lat_lon);
  const auto convergence = run_tool("GeoConvert -c -z 31n -p 8", lat_lon);
  std::vector<UtmByTools> out(ecef.size());
  for (size_t i = 0; i < ecef.size(); ++i) {
    std::istringstream g(grid[i]), c(convergence[i]);
    std::string zone;
    double gamma_deg = 0;
    g >> zone >> out[i].enh_m(0) >> out[i].enh_m(1);
    out[i].enh_m(2) = heights[i];
    c >> gamma_deg >> out[i].scale;
    out[i].convergence_rad = gamma_deg * kDeg;
  }
  return out;
}

// (E, N, h) in zone 31N -> ECEF, by GeoConvert and CartConvert.
std::vector<Eigen::Vector3d> ecef_by_tools(const std::vector<Eigen::Vector3d>& enh) {
  std::vector<std::string> lines;
  for (const auto& p : enh) {
    std::ostringstream s;
    s.precision(17);
    s << "31n " << p(0) << ' ' << p(1);
    lines.push_back(s.str());
  }
  const auto geodetic = run_tool("GeoConvert -p 10", lines);
  for (size_t i = 0; i < lines.size(); ++i) {
    std::ostringstream s;
    s.precision(17);
    s << geodetic[i] << ' ' << enh[i](2);
    lines[i] = s.str();
  }
  const auto ecef = run_tool("CartConvert -p 7", lines);
  std::vector<Eigen::Vector3d> out;
  for (const auto& line : ecef) {
    std::istringstream s(line);
    Eigen::Vector3d p;
    s >> p(0) >> p(1) >> p(2);
    out.push_back(p);
  }
  return out;
}

// A calibration block at 1:5000 and 1:10000, or at 1:60000 and 1:30000.
SimulationSpec calibration_spec(double scale) {
  SimulationSpec spec;
  spec.seed = 23;
  spec.frame.kind = FrameKind::geocentric;
  spec.area_lat_rad = 41.6 * kDeg;
  spec.area_lon_rad = 1.5 * kDeg;
  spec.camera.c = 0.15302;
  spec.camera_given = spec.camera;
  spec.camera_given.c = 0.153;
  FlightSpec low;  // 1:5000
  low.photo_scale = 5000;
  low.strips = 3;
  low.photos_per_strip = 8;
  low.cross_strips = 2;
  FlightSpec high = low;  // 1:10000 over the same area
  high.photo_scale = 10000;
  high.strips = 2;
  high.photos_per_strip = 5;
  high.cross_strips = 1;
  spec.flights = {low, high};
  if (scale == 60000) {  // 1:60000 and 1:30000, the heights separating c from the lever arm
    low.photo_scale = 60000;
    high.photo_scale = 30000;
    spec.flights = {low, high};
  }
  spec.boresight_rad = {5 * kArcmin, -32 * kArcsec, 3 * kArcmin};
  spec.lever_given_m_camera = {0.0, 0.0, 1.2};
  spec.lever_m_camera = {0.075, 0.0, 1.283};
  return spec;
}

// The geocentric block in UTM zone 31N, converted by the tools.
Block utm_block_by_tools(const Block& geo, UtmModel model) {
  Block utm = geo;
  utm.frame = Frame{};
  utm.frame.kind = FrameKind::utm;
  utm.frame.utm_zone = 31;
  utm.frame.utm_model = model;
  // The physical sigmas of the GPS and control coordinates, given per
  // observation, are k times larger in E and N.
  for (auto& gps : utm.gps) gps.sigma_m = geo.sigmas.gps_m;
  for (auto& point : utm.points)
    if (point.kind == PointKind::control) point.sigma_m = geo.sigmas.control_m;
  std::vector<Eigen::Vector3d*> sigmas;
  std::vector<Eigen::Vector3d*> targets;
  std::vector<Eigen::Vector3d> photo_positions(utm.photos.size());
  for (auto& gps : utm.gps) {
    targets.push_back(&gps.position_m);
    sigmas.push_back(&gps.sigma_m);
  }
  for (size_t i = 0; i < utm.photos.size(); ++i) {
    const auto& eo = *utm.photos[i].eo;
    photo_positions[i] = {eo[0], eo[1], eo[2]};
    targets.push_back(&photo_positions[i]);
    sigmas.push_back(nullptr);
  }
  for (auto& point : utm.points) {
    if (point.kind != PointKind::tie) {
      targets.push_back(&point.given);
      sigmas.push_back(point.kind == PointKind::control ? &point.sigma_m : nullptr);
    }
    if (point.approx) {
      targets.push_back(&*point.approx);
      sigmas.push_back(nullptr);
    }
  }
  std::vector<Eigen::Vector3d> ecef;
  for (const auto* p : targets) ecef.push_back(*p);
  const std::vector<UtmByTools> converted = utm_by_tools(ecef);
  for (size_t i = 0; i < targets.size(); ++i) {
    *targets[i] = converted[i].enh_m;
    if (sigmas[i] != nullptr) sigmas[i]->head<2>() *= converted[i].scale;
  }
  const size_t first_photo = utm.gps.size();
  for (size_t i = 0; i < utm.photos.size(); ++i) {
    // The geocentric attitude is relative to local level ENU, the utm one to
    // the grid: R_grid = Rz(gamma) R_enu.
    auto& eo = *utm.photos[i].eo;
    const double gamma = converted[first_photo + i].convergence_rad;
    const Eigen::Vector3d opk =
        opk_from_rotation(rotation_z(gamma) * rotation_opk({eo[3], eo[4], eo[5]}));
    eo = {photo_positions[i](0),
          photo_positions[i](1),
          photo_positions[i](2),
          opk(0),
          opk(1),
          opk(2)};
    utm.photos[i].velocity_m_s.reset();  // used only by a synchronisation estimate
  }
  return utm;
}

void free_calibration(Block& block) {
  for (const char* name :
       {"camera.cam.c", "camera.cam.x0", "camera.cam.y0", "mount.m1.lever", "mount.m1.boresight"})
    block.estimates.push_back({name, std::nullopt, {}});
}

std::map<std::string, ParameterResult> by_name(const AdjustmentResult& result) {
  std::map<std::string, ParameterResult> out;
  for (const auto& p : result.parameters) out[p.name] = p;
  return out;
}

struct Differences {
  double camera_m = 0, lever_m = 0, boresight_rad = 0, points_m = 0, sigma_ratio = 0;
  int points = 0;
};

Differences compare(const AdjustmentResult& geo, const AdjustmentResult& utm) {
  const auto a = by_name(geo), b = by_name(utm);
  Differences d;
  const auto track = [&](const std::string& name, double& largest) {
    largest = std::max(largest, std::abs(a.at(name).value - b.at(name).value));
    d.sigma_ratio = std::max(d.sigma_ratio, std::abs(b.at(name).sigma / a.at(name).sigma - 1));
  };
  for (const char* c : {"c", "x0", "y0"}) track(std::string("camera.cam.") + c, d.camera_m);
  for (const char* c : {"x", "y", "z"}) track(std::string("mount.m1.lever.") + c, d.lever_m);
  for (const char* c : {"omega", "phi", "kappa"})
    track(std::string("mount.m1.boresight.") + c, d.boresight_rad);
  std::vector<std::string> names;
  std::vector<Eigen::Vector3d> enh;
  for (const auto& [name, p] : b) {
    if (name.rfind("point.", 0) != 0 || !name.ends_with(".X")) continue;
    const std::string stem = name.substr(0, name.size() - 1);
    names.push_back(stem);
    enh.emplace_back(p.value, b.at(stem + "Y").value, b.at(stem + "Z").value);
  }
  const auto ecef = ecef_by_tools(enh);
  for (size_t i = 0; i < names.size(); ++i) {
    const Eigen::Vector3d x(a.at(names[i] + "X").value, a.at(names[i] + "Y").value,
                            a.at(names[i] + "Z").value);
    d.points_m = std::max(d.points_m, (ecef[i] - x).norm());
    ++d.points;
  }
  return d;
}

}  // namespace

TEST_CASE("map frame: utm adjusts a block converted by GeographicLib's tools as geocentric does",
          "[system][map_frame]") {
  if (!have_tools()) {
    WARN("CartConvert/GeoConvert not installed (Debian geographiclib-tools): test skipped");
    return;
  }
  const double scale = GENERATE(5000.0, 60000.0);
  SimulatedBlock sim = simulate(calibration_spec(scale));
  free_calibration(sim.block);
  const AdjustmentResult geo = adjust_block(sim.block, {});
  const AdjustmentResult rigorous =
      adjust_block(utm_block_by_tools(sim.block, UtmModel::rigorous), {});
  const AdjustmentResult plane = adjust_block(utm_block_by_tools(sim.block, UtmModel::plane), {});
  for (const auto* r : {&geo, &rigorous, &plane}) {
    INFO(r->summary.message);
    REQUIRE(r->summary.converged());
  }
  const Differences d = compare(geo, rigorous);
  const Differences p = compare(geo, plane);
  INFO("rigorous: camera " << d.camera_m * 1e6 << " um, lever " << d.lever_m * 1e3
                           << " mm, boresight " << d.boresight_rad / kArcsec << " arcsec, points "
                           << d.points_m * 1e3 << " mm over " << d.points << ", sigmas "
                           << d.sigma_ratio * 100 << " %");
  INFO("plane: camera " << p.camera_m * 1e6 << " um, lever " << p.lever_m * 1e3 << " mm, boresight "
                        << p.boresight_rad / kArcsec << " arcsec, points " << p.points_m * 1e3
                        << " mm");
  // The rigorous frame evaluates the same equations as geocentric in
  // another Cartesian frame; what remains is the solver's convergence
  // (tolerance 1e-8 on the cost), the tools' printed precision (1e-7 m,
  // 1e-10 deg) and the diagonal sigma transformation (map_frame_result.hpp).
  CHECK(d.camera_m < 0.1e-6);
  CHECK(d.lever_m < 1e-3);
  CHECK(d.boresight_rad < 0.1 * kArcsec);
  CHECK(d.points > (scale == 5000 ? 100 : 20));
  CHECK(d.points_m < 1e-3);
  CHECK(d.sigma_ratio < 0.01);
  // The plane model is off by the point-scale and curvature distortion:
  // tens of um in c, far outside the rigorous bounds.
  CHECK(p.camera_m > 10e-6);
  CHECK(p.lever_m > 10 * d.lever_m);
  WARN("1:" << scale << " rigorous: camera " << d.camera_m * 1e6 << " um, lever " << d.lever_m * 1e3
            << " mm, boresight " << d.boresight_rad / kArcsec << " arcsec, points "
            << d.points_m * 1e3 << " mm, sigmas " << d.sigma_ratio * 100 << " %; plane: camera "
            << p.camera_m * 1e6 << " um, lever " << p.lever_m * 1e3 << " mm, boresight "
            << p.boresight_rad / kArcsec << " arcsec, points " << p.points_m * 1e3 << " mm");
}
