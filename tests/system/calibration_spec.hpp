// System-test support: the OEEPE-like calibration block of
// tests/system/calibration_block_test.cpp (docs/simulation.md, "Test
// scenarios"), shared by the tests that adjust it, and the angle units its
// truth is written in.
#pragma once

#include "alidade/models/block.hpp"
#include "alidade/models/simulation/simulator.hpp"

#include <numbers>
#include <optional>

namespace alidade::testing {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kArcmin = kDeg / 60;
constexpr double kArcsec = kDeg / 3600;

// 1:5000 (3 strips of 8, 2 cross strips) and 1:10000 (2 strips of 5, 1
// cross strip) in utm 31N; 3.6 um, 5 cm, 0.003 deg; a boresight of some
// arc-minutes, the lever arm 7.5 cm along the flight and 8.3 cm in height
// off its nominal value, the principal distance 20 um off, a horizontal
// block GPS shift and a heading drift per strip.
inline models::SimulationSpec calibration_spec() {
  models::SimulationSpec spec;
  spec.title = "OEEPE-like calibration block";
  spec.frame.kind = models::FrameKind::utm;
  spec.frame.utm_zone = 31;
  // The lab calibration's principal distance is 20 um short, its principal
  // point 5 and -8 um off.
  spec.camera.c = 0.15302;
  spec.camera.x0 = 5e-6;
  spec.camera.y0 = -8e-6;
  spec.camera_given = spec.camera;
  spec.camera_given.c = 0.153;
  spec.camera_given.x0 = 0;
  spec.camera_given.y0 = 0;
  models::FlightSpec low;  // 1:5000
  low.photo_scale = 5000;
  low.strips = 3;
  low.photos_per_strip = 8;
  low.cross_strips = 2;
  low.velocity_m_s = {60, 66};    // nearly constant, as in the OEEPE flights
  models::FlightSpec high = low;  // 1:10000 over the same area
  high.photo_scale = 10000;
  high.strips = 2;
  high.photos_per_strip = 5;
  high.cross_strips = 1;
  spec.flights = {low, high};
  spec.image_sigma_m = 3.6e-6;
  spec.gps_sigma_m = 0.05;
  spec.imu_sigma_rad = 0.003 * kDeg;
  spec.boresight_rad = {5 * kArcmin + 26 * kArcsec, -32 * kArcsec, 3 * kArcmin + 36 * kArcsec};
  spec.lever_given_m_camera = {0.0, 0.0, 1.2};
  spec.lever_m_camera = {0.075, 0.0, 1.283};
  spec.gps_drift_scope = models::DriftScope::block;
  spec.gps_shift_m = {{0.12, -0.08, 0.0}};
  spec.imu_drift_scope = models::DriftScope::strip;
  // Heading drifts of 5-12 urad/s: 0.3 mrad (1 arcmin) at the ends of a 50 s strip.
  spec.imu_rate_rad_s = {{0, 0, 8e-6}, {0, 0, -1.2e-5}, {0, 0, 5e-6}, {0, 0, -6e-6},
                         {0, 0, 1e-5}, {0, 0, -9e-6},   {0, 0, 7e-6}, {0, 0, -5e-6}};
  return spec;
}

// Camera c, x0, y0, lever arm, boresight and heading rate per strip free.
inline void free_calibration(models::Block& block) {
  for (const char* name :
       {"camera.cam.c", "camera.cam.x0", "camera.cam.y0", "mount.m1.lever", "mount.m1.boresight"})
    block.estimates.push_back({name, std::nullopt, {}});
  block.imu_drift.rate = true;
  block.imu_drift.angles = {false, false, true};
}

}  // namespace alidade::testing
