// SimulationSpec::validate (see simulator.hpp): what makes a spec impossible to simulate.
#include "alidade/models/simulation/simulator.hpp"

#include <cmath>
#include <numbers>

namespace alidade::models {
namespace {

constexpr double kPi = std::numbers::pi;

std::string check_spec(const SimulationSpec& spec) {
  auto positive = [](double v) { return v > 0 && std::isfinite(v); };
  auto non_negative = [](double v) { return v >= 0 && std::isfinite(v); };
  const Frame& f = spec.frame;
  if (f.kind == FrameKind::utm && (f.utm_zone < 1 || f.utm_zone > 60))
    return "utm zone must lie in 1..60";
  if (f.kind == FrameKind::local && !(std::abs(f.origin_lat) < kPi / 2))
    return "local origin latitude must lie in (-90, 90) deg";
  if (!(std::abs(spec.area_lat_rad) < 89 * kSimulatorDegree))
    return "area latitude must lie in (-89, 89) deg";
  if (!positive(spec.camera.c)) return "camera principal distance must be positive";
  if (spec.camera.calibration == CalibrationModel::ebner && !positive(spec.camera.ebner_base))
    return "Ebner calibration needs a positive base length";
  if (!spec.camera_given.id.empty() && spec.camera_given.calibration != spec.camera.calibration)
    return "given and true camera must use the same calibration model";
  if (!positive(spec.format_m)) return "image format must be positive";
  if (spec.flights.empty()) return "at least one flight is needed";
  for (const FlightSpec& flight : spec.flights) {
    if (!(flight.flying_height_m > 0) && !positive(flight.photo_scale))
      return "a flight needs a positive photo scale or flying height";
    if (flight.strips < 1) return "a flight needs at least one strip";
    if (!(flight.strip_length_m > 0) && flight.photos_per_strip < 2)
      return "a strip needs at least two photos (or a strip length)";
    if (!(flight.forward_overlap >= 0.5 && flight.forward_overlap < 0.95))
      return "forward overlap must lie in [0.5, 0.95) for stereo models";
    if (!(flight.side_overlap >= 0 && flight.side_overlap < 0.9))
      return "side overlap must lie in [0, 0.9)";
    if (flight.cross_strips < 0) return "cross strips must not be negative";
    if (!non_negative(flight.exposure_interval_s)) return "exposure interval must not be negative";
    if (!(flight.exposure_interval_s > 0)) {
      if (flight.velocity_m_s.empty()) return "strip velocities or an exposure interval are needed";
      for (double v : flight.velocity_m_s)
        if (!positive(v)) return "strip velocities must be positive";
    }
  }
  if (!non_negative(spec.strip_gap_s)) return "strip gap must not be negative";
  if (!non_negative(spec.terrain_relief_m) || !positive(spec.terrain_wavelength_m))
    return "terrain relief must not be negative and its wavelength must be positive";
  if (!non_negative(spec.position_jitter_m) || !non_negative(spec.tilt_sigma_rad) ||
      !non_negative(spec.crab_sigma_rad))
    return "aircraft motion sigmas must not be negative";
  if (!non_negative(spec.tie_spacing_m) || !non_negative(spec.control_spacing_m))
    return "point spacings must not be negative";
  if (spec.check_points < 0) return "check points must not be negative";
  if (!positive(spec.image_sigma_m) || !positive(spec.gps_sigma_m) ||
      !positive(spec.imu_sigma_rad) || !positive(spec.control_sigma_m))
    return "observation sigmas must be positive (add_noise = false gives exact observations)";
  if (!non_negative(spec.approx_position_sigma_m) || !non_negative(spec.approx_angle_sigma_rad) ||
      !non_negative(spec.approx_point_sigma_m))
    return "approximation perturbations must not be negative";
  auto drift_lists = [](DriftScope scope, size_t a, size_t b) {
    if (scope == DriftScope::none) return a == 0 && b == 0;
    if (scope == DriftScope::block) return a <= 1 && b <= 1;
    return true;
  };
  if (!drift_lists(spec.gps_drift_scope, spec.gps_shift_m.size(), spec.gps_velocity_m_s.size()))
    return "GPS drift values need a scope (block: at most one value each)";
  if (!drift_lists(spec.imu_drift_scope, spec.imu_offset_rad.size(), spec.imu_rate_rad_s.size()))
    return "IMU drift values need a scope (block: at most one value each)";
  return {};
}

}  // namespace

std::string SimulationSpec::validate() const {
  return check_spec(*this);
}

}  // namespace alidade::models
