// The spec file of `alidade simulate` (see simulation_spec.hpp).
#include "alidade/io/formats/simulation_spec.hpp"

#include "alidade/io/files/text_file.hpp"
#include "alidade/models/input_error.hpp"

#include <charconv>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

namespace alidade::io {
namespace {

using models::InputError;
using models::SourceLocation;

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kArcsec = kDeg / 3600;

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string_view> split(std::string_view s, char separator) {
  std::vector<std::string_view> parts;
  size_t start = 0;
  while (true) {
    const auto end = s.find(separator, start);
    parts.push_back(trim(s.substr(start, end - start)));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

struct Value {
  std::string_view text;
  SourceLocation where;

  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(where, message, std::string(text));
  }
  double number() const { return parse_number(text); }
  double parse_number(std::string_view t) const {
    double value = 0;
    const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (t.empty() || error != std::errc() || end != t.data() + t.size() || !std::isfinite(value))
      fail("expected a number");
    return value;
  }
  int integer(int minimum) const {
    const double value = number();
    if (value != std::floor(value) || value < minimum || value > 1e6)
      fail("expected an integer >= " + std::to_string(minimum));
    return static_cast<int>(value);
  }
  bool on_off() const {
    if (text == "on") return true;
    if (text == "off") return false;
    fail("expected on or off");
  }
  std::vector<double> numbers() const {
    std::vector<double> values;
    for (const auto part : split(text, ',')) values.push_back(parse_number(part));
    return values;
  }
  Eigen::Vector3d vector3(double scale) const {
    const auto values = numbers();
    if (values.size() != 3) fail("expected three comma-separated numbers");
    return Eigen::Vector3d(values[0], values[1], values[2]) * scale;
  }
  // Vectors separated by `;`, e.g. `0,0,1; 0,0,-1`.
  std::vector<Eigen::Vector3d> vectors3(double scale) const {
    std::vector<Eigen::Vector3d> list;
    for (const auto part : split(text, ';')) list.push_back(Value{part, where}.vector3(scale));
    return list;
  }
  template <typename Enum>
  Enum choice(const std::map<std::string_view, Enum>& options) const {
    const auto it = options.find(text);
    if (it == options.end()) {
      std::string names;
      for (const auto& [name, value] : options)
        names += (names.empty() ? "" : ", ") + std::string(name);
      fail("expected one of " + names);
    }
    return it->second;
  }
};

using Setter = std::function<void(const Value&, SimulationRequest&)>;

void set_flight(const Value& v, SimulationRequest& r, bool& first_flight) {
  const auto values = v.numbers();
  if (values.size() != 4)
    v.fail("expected flight = FLYING_HEIGHT_M, STRIPS, PHOTOS_PER_STRIP, CROSS_STRIPS");
  models::FlightSpec flight = r.spec.flights.front();
  if (!(values[0] > 0)) v.fail("expected a flying height > 0");
  flight.flying_height_m = values[0];
  for (int i = 1; i < 4; ++i)
    if (values[i] != std::floor(values[i]) || values[i] < (i == 3 ? 0 : 1))
      v.fail("expected whole numbers of strips and photos");
  flight.strips = static_cast<int>(values[1]);
  flight.photos_per_strip = static_cast<int>(values[2]);
  flight.cross_strips = static_cast<int>(values[3]);
  if (first_flight) r.spec.flights.clear();
  first_flight = false;
  r.spec.flights.push_back(flight);
}

// Keys that apply to every flight (set before or after the `flight` lines).
void for_all_flights(SimulationRequest& r, const std::function<void(models::FlightSpec&)>& set) {
  for (auto& flight : r.spec.flights) set(flight);
}

using Setters = std::map<std::string, Setter>;

// Title, seed, frame and area.
void add_block_keys(Setters& s) {
  using models::FrameKind;
  s["title"] = [](const Value& v, SimulationRequest& r) { r.spec.title = std::string(v.text); };
  s["seed"] = [](const Value& v, SimulationRequest& r) { r.spec.seed = v.integer(0); };
  s["frame"] = [](const Value& v, SimulationRequest& r) {
    r.spec.frame.kind = v.choice<FrameKind>({{"local", FrameKind::local},
                                             {"utm", FrameKind::utm},
                                             {"geocentric", FrameKind::geocentric}});
  };
  s["utm_zone"] = [](const Value& v, SimulationRequest& r) {
    const char hemisphere = v.text.empty() ? ' ' : v.text.back();
    if (hemisphere != 'N' && hemisphere != 'S') v.fail("expected a zone like 31N or 33S");
    r.spec.frame.utm_zone = Value{v.text.substr(0, v.text.size() - 1), v.where}.integer(1);
    if (r.spec.frame.utm_zone > 60) v.fail("expected a zone 1..60");
    r.spec.frame.northern = hemisphere == 'N';
  };
  s["area_lat_deg"] = [](const Value& v, SimulationRequest& r) {
    r.spec.area_lat_rad = v.number() * kDeg;
  };
  s["area_lon_deg"] = [](const Value& v, SimulationRequest& r) {
    r.spec.area_lon_rad = v.number() * kDeg;
  };
}

// The true and the given camera, and the format.
void add_camera_keys(Setters& s) {
  s["camera_c_mm"] = [](const Value& v, SimulationRequest& r) {
    r.spec.camera.c = v.number() * 1e-3;
  };
  s["camera_x0_mm"] = [](const Value& v, SimulationRequest& r) {
    r.spec.camera.x0 = v.number() * 1e-3;
  };
  s["camera_y0_mm"] = [](const Value& v, SimulationRequest& r) {
    r.spec.camera.y0 = v.number() * 1e-3;
  };
  s["given_c_mm"] = [](const Value& v, SimulationRequest& r) { r.given_c_m = v.number() * 1e-3; };
  s["given_x0_mm"] = [](const Value& v, SimulationRequest& r) { r.given_x0_m = v.number() * 1e-3; };
  s["given_y0_mm"] = [](const Value& v, SimulationRequest& r) { r.given_y0_m = v.number() * 1e-3; };
  s["format_mm"] = [](const Value& v, SimulationRequest& r) {
    r.spec.format_m = v.number() * 1e-3;
  };
}

// Keys applied to every flight, and the time between strips.
void add_flight_keys(Setters& s) {
  s["heading_deg"] = [](const Value& v, SimulationRequest& r) {
    const double heading = v.number() * kDeg;
    for_all_flights(r, [&](models::FlightSpec& f) { f.heading_rad = heading; });
  };
  s["forward_overlap"] = [](const Value& v, SimulationRequest& r) {
    const double overlap = v.number();
    for_all_flights(r, [&](models::FlightSpec& f) { f.forward_overlap = overlap; });
  };
  s["side_overlap"] = [](const Value& v, SimulationRequest& r) {
    const double overlap = v.number();
    for_all_flights(r, [&](models::FlightSpec& f) { f.side_overlap = overlap; });
  };
  s["velocity_m_s"] = [](const Value& v, SimulationRequest& r) {
    const auto speeds = v.numbers();
    for_all_flights(r, [&](models::FlightSpec& f) { f.velocity_m_s = speeds; });
  };
  s["strip_gap_s"] = [](const Value& v, SimulationRequest& r) { r.spec.strip_gap_s = v.number(); };
}

// Terrain and the aircraft's motion.
void add_terrain_and_motion_keys(Setters& s) {
  s["terrain_height_m"] = [](const Value& v, SimulationRequest& r) {
    r.spec.terrain_height_m = v.number();
  };
  s["terrain_relief_m"] = [](const Value& v, SimulationRequest& r) {
    r.spec.terrain_relief_m = v.number();
  };
  s["terrain_wavelength_m"] = [](const Value& v, SimulationRequest& r) {
    r.spec.terrain_wavelength_m = v.number();
  };
  s["position_jitter_m"] = [](const Value& v, SimulationRequest& r) {
    r.spec.position_jitter_m = v.number();
  };
  s["tilt_sigma_deg"] = [](const Value& v, SimulationRequest& r) {
    r.spec.tilt_sigma_rad = v.number() * kDeg;
  };
  s["crab_sigma_deg"] = [](const Value& v, SimulationRequest& r) {
    r.spec.crab_sigma_rad = v.number() * kDeg;
  };
}

// Tie, control and check points.
void add_point_keys(Setters& s) {
  using models::ControlKind;
  using models::ControlPattern;
  using models::TiePattern;
  s["tie_pattern"] = [](const Value& v, SimulationRequest& r) {
    r.spec.tie_pattern =
        v.choice<TiePattern>({{"grid", TiePattern::grid}, {"strip_ends", TiePattern::strip_ends}});
  };
  s["tie_spacing_m"] = [](const Value& v, SimulationRequest& r) {
    r.spec.tie_spacing_m = v.number();
  };
  s["control_pattern"] = [](const Value& v, SimulationRequest& r) {
    r.spec.control_pattern = v.choice<ControlPattern>({{"none", ControlPattern::none},
                                                       {"corners", ControlPattern::corners},
                                                       {"grid", ControlPattern::grid}});
  };
  s["control_kind"] = [](const Value& v, SimulationRequest& r) {
    r.spec.control_kind = v.choice<ControlKind>({{"full", ControlKind::full},
                                                 {"planimetric", ControlKind::planimetric},
                                                 {"height", ControlKind::height}});
  };
  s["control_spacing_m"] = [](const Value& v, SimulationRequest& r) {
    r.spec.control_spacing_m = v.number();
  };
  s["check_points"] = [](const Value& v, SimulationRequest& r) {
    r.spec.check_points = v.integer(0);
  };
}

// Which observations exist, their noise and the perturbation of the approximations.
void add_observation_keys(Setters& s) {
  s["with_gps"] = [](const Value& v, SimulationRequest& r) { r.spec.with_gps = v.on_off(); };
  s["with_imu"] = [](const Value& v, SimulationRequest& r) { r.spec.with_imu = v.on_off(); };
  s["add_noise"] = [](const Value& v, SimulationRequest& r) { r.spec.add_noise = v.on_off(); };
  s["image_sigma_um"] = [](const Value& v, SimulationRequest& r) {
    r.spec.image_sigma_m = v.number() * 1e-6;
  };
  s["gps_sigma_m"] = [](const Value& v, SimulationRequest& r) { r.spec.gps_sigma_m = v.number(); };
  s["imu_sigma_deg"] = [](const Value& v, SimulationRequest& r) {
    r.spec.imu_sigma_rad = v.number() * kDeg;
  };
  s["control_sigma_m"] = [](const Value& v, SimulationRequest& r) {
    r.spec.control_sigma_m = v.number();
  };
  s["approx_position_sigma_m"] = [](const Value& v, SimulationRequest& r) {
    r.spec.approx_position_sigma_m = v.number();
  };
  s["approx_angle_sigma_deg"] = [](const Value& v, SimulationRequest& r) {
    r.spec.approx_angle_sigma_rad = v.number() * kDeg;
  };
  s["approx_point_sigma_m"] = [](const Value& v, SimulationRequest& r) {
    r.spec.approx_point_sigma_m = v.number();
  };
}

// The true and the given mount.
void add_mount_keys(Setters& s) {
  s["lever_m"] = [](const Value& v, SimulationRequest& r) { r.spec.lever_m_camera = v.vector3(1); };
  s["lever_given_m"] = [](const Value& v, SimulationRequest& r) {
    r.spec.lever_given_m_camera = v.vector3(1);
  };
  s["boresight_arcsec"] = [](const Value& v, SimulationRequest& r) {
    r.spec.boresight_rad = v.vector3(kArcsec);
  };
  s["boresight_given_arcsec"] = [](const Value& v, SimulationRequest& r) {
    r.spec.boresight_given_rad = v.vector3(kArcsec);
  };
  s["sync_s"] = [](const Value& v, SimulationRequest& r) { r.spec.sync_s = v.number(); };
  s["trajectory_rate_hz"] = [](const Value& v, SimulationRequest& r) {
    r.trajectory_rate_hz = v.number();
    if (!(*r.trajectory_rate_hz >= 1)) v.fail("expected a trajectory rate of at least 1 Hz");
  };
  s["trajectory_wander_deg"] = [](const Value& v, SimulationRequest& r) {
    r.trajectory_wander_rad = v.number() * kDeg;
  };
}

// GPS and IMU drift truth and what the project estimates of them.
void add_drift_keys(Setters& s) {
  using models::DriftScope;
  const std::map<std::string_view, DriftScope> scopes{
      {"none", DriftScope::none}, {"block", DriftScope::block}, {"strip", DriftScope::strip}};
  s["gps_drift_scope"] = [scopes](const Value& v, SimulationRequest& r) {
    r.spec.gps_drift_scope = v.choice(scopes);
  };
  s["gps_shift_m"] = [](const Value& v, SimulationRequest& r) {
    r.spec.gps_shift_m = v.vectors3(1);
  };
  s["gps_velocity_m_s"] = [](const Value& v, SimulationRequest& r) {
    r.spec.gps_velocity_m_s = v.vectors3(1);
  };
  s["imu_drift_scope"] = [scopes](const Value& v, SimulationRequest& r) {
    r.spec.imu_drift_scope = v.choice(scopes);
  };
  s["imu_offset_arcsec"] = [](const Value& v, SimulationRequest& r) {
    r.spec.imu_offset_rad = v.vectors3(kArcsec);
  };
  s["imu_rate_arcsec_s"] = [](const Value& v, SimulationRequest& r) {
    r.spec.imu_rate_rad_s = v.vectors3(kArcsec);
  };
  s["gps_drift_estimate"] = [](const Value& v, SimulationRequest& r) {
    for (const auto part : split(v.text, ',')) {
      if (part == "shift")
        r.gps_drift.shift = true;
      else if (part == "velocity")
        r.gps_drift.velocity = true;
      else
        v.fail("expected shift and/or velocity");
    }
  };
  s["imu_drift_estimate"] = [](const Value& v, SimulationRequest& r) {
    for (const auto part : split(v.text, ',')) {
      if (part == "offset")
        r.imu_drift.offset = true;
      else if (part == "rate")
        r.imu_drift.rate = true;
      else
        v.fail("expected offset and/or rate");
    }
  };
  s["imu_drift_angles"] = [](const Value& v, SimulationRequest& r) {
    r.imu_drift.angles = {false, false, false};
    for (const auto part : split(v.text, ',')) {
      if (part == "roll")
        r.imu_drift.angles[0] = true;
      else if (part == "pitch")
        r.imu_drift.angles[1] = true;
      else if (part == "heading")
        r.imu_drift.angles[2] = true;
      else
        v.fail("expected roll, pitch and/or heading");
    }
  };
}

// The project's adjust record.
void add_adjust_keys(Setters& s) {
  s["iterations"] = [](const Value& v, SimulationRequest& r) {
    r.adjust.iterations = v.integer(1);
  };
  s["vce"] = [](const Value& v, SimulationRequest& r) { r.adjust.vce = v.on_off(); };
  s["snooping"] = [](const Value& v, SimulationRequest& r) { r.adjust.snooping = v.on_off(); };
}

Setters setters() {
  Setters s;
  add_block_keys(s);
  add_camera_keys(s);
  add_flight_keys(s);
  add_terrain_and_motion_keys(s);
  add_point_keys(s);
  add_observation_keys(s);
  add_mount_keys(s);
  add_drift_keys(s);
  add_adjust_keys(s);
  return s;
}

}  // namespace

SimulationRequest parse_simulation_spec(std::string_view text, const std::string& name) {
  static const Setters kSetters = setters();
  SimulationRequest request;
  std::set<std::string> seen;
  bool first_flight = true;
  std::istringstream lines{std::string(text)};
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    const SourceLocation where{name, number};
    std::string_view content = line;
    content = trim(content.substr(0, content.find('#')));
    if (content.empty()) continue;
    const auto equals = content.find('=');
    if (equals == std::string_view::npos)
      throw InputError(where, "expected key = value", std::string(content));
    const std::string key(trim(content.substr(0, equals)));
    const Value value{trim(content.substr(equals + 1)), where};
    if (key == "flight") {
      set_flight(value, request, first_flight);
    } else if (key == "estimate") {
      for (const auto part : split(value.text, ' '))
        if (!part.empty()) request.estimates.push_back({std::string(part), std::nullopt, where});
    } else {
      const auto setter = kSetters.find(key);
      if (setter == kSetters.end()) throw InputError(where, "unknown key", key);
      if (!seen.insert(key).second) throw InputError(where, "key given twice", key);
      setter->second(value, request);
    }
  }
  if (request.spec.frame.kind == models::FrameKind::utm && request.spec.frame.utm_zone == 0) {
    request.spec.frame.utm_zone =
        static_cast<int>(std::floor((request.spec.area_lon_rad / kDeg + 180) / 6)) % 60 + 1;
    request.spec.frame.northern = request.spec.area_lat_rad >= 0;
  }
  if (request.spec.frame.kind == models::FrameKind::local) {
    request.spec.frame.origin_lat = request.spec.area_lat_rad;
    request.spec.frame.origin_lon = request.spec.area_lon_rad;
    request.spec.frame.origin_h = 0;
  }
  if (request.given_c_m || request.given_x0_m || request.given_y0_m) {
    models::Camera given = request.spec.camera;
    given.c = request.given_c_m.value_or(given.c);
    given.x0 = request.given_x0_m.value_or(given.x0);
    given.y0 = request.given_y0_m.value_or(given.y0);
    request.spec.camera_given = given;
  }
  if ((request.gps_drift.shift || request.gps_drift.velocity) &&
      request.spec.gps_drift_scope == models::DriftScope::none)
    throw InputError({name, 0}, "gps_drift_estimate needs gps_drift_scope = block or strip");
  if ((request.imu_drift.offset || request.imu_drift.rate) &&
      request.spec.imu_drift_scope == models::DriftScope::none)
    throw InputError({name, 0}, "imu_drift_estimate needs imu_drift_scope = block or strip");
  if (const std::string problem = request.spec.validate(); !problem.empty())
    throw InputError({name, 0}, problem);
  return request;
}

SimulationRequest read_simulation_spec(const std::filesystem::path& path) {
  const auto text = read_text_file(path);
  if (!text) throw InputError({path.string(), 0}, "cannot read the spec file");
  return parse_simulation_spec(*text, path.string());
}

void apply_request(const SimulationRequest& request, models::Block& block) {
  block.estimates.insert(block.estimates.end(), request.estimates.begin(), request.estimates.end());
  block.gps_drift.shift = request.gps_drift.shift;
  block.gps_drift.velocity = request.gps_drift.velocity;
  block.imu_drift.offset = request.imu_drift.offset;
  block.imu_drift.rate = request.imu_drift.rate;
  block.imu_drift.angles = request.imu_drift.angles;
  block.adjust = request.adjust;
}

}  // namespace alidade::io
