// Synthetic aerial blocks with their truth, for tests and the `simulate` command.
//
// A SimulationSpec describes a flight over an area: one or more flights
// (photo scales) of parallel strips plus optional cross strips, a terrain,
// tie, control and check points, the sensors' true auxiliary parameters and
// the noise of every observation kind. simulate() returns
//   - a Block whose observations are the predictions of the observation
//     models of image_observation.hpp, gps_observation.hpp and
//     imu_observation.hpp at the true state, plus Gaussian noise drawn from
//     std::mt19937 streams seeded with `seed` and, for image points, a hash
//     of (seed, photo, point) (the same spec gives the same block);
//     the approximations Photo::eo and Point::approx are the truth plus
//     Gaussian perturbations, so an adjustment can start from them; the
//     mount and camera hold their *given* (nominal) values; control points
//     carry their given coordinates (truth plus control noise), check points
//     the true ones; Photo::velocity_m_s is the true antenna velocity;
//   - the truth: every photo's exterior orientation, every point, the camera,
//     lever arm, boresight, synchronisation, GPS and IMU drifts per scope and
//     the datum transfer, in the block's frame and the parameter order of
//     problem_builder.hpp.
//
// Geometry. The area is laid out in the tangent plane at (area_lat, area_lon):
// strip positions are (east, north) in that plane, heights are ellipsoidal.
// Physical truth is frame-independent: projection centres and points are
// geodetic positions, the camera attitude is a rotation into local-level ENU
// at the projection centre, nominally x along the flight direction, y to the
// left and z up (the camera looks along -z), with Gaussian tilts and crab.
// Each is then expressed in the block's frame (docs/project-format.md, "Conventions"): geocentric
// takes the ENU attitude as it is; utm and local take the attitude relative to the frame axes,
// R_frame = rot(J) R_enu, rot(J) the orthogonal factor of the Jacobian J = d(frame
// coordinates)/d(local ENU), J found by central differences through GeographicLib (independent of
// frames.hpp's analytic chains, so a test can compare frames). Antenna velocities, GPS and control
// noise are physical ENU vectors mapped through J, so two frames simulated from the same spec see
// the same physical noise.
//
// Timing: photos of a strip are exposed every base / velocity seconds
// (base = (1 - forward overlap) x format x scale); strips follow each other
// after `strip_gap_s`. Each strip's drift reference time t0 is the mean of
// its exposure times (StripT0::mean); block-scope drifts use the mean over
// all photos, as problem_builder does.
//
// The block's gps_drift and imu_drift carry the truth's scope with nothing
// estimated; the datum transfer is fixed. What to estimate is the caller's
// choice (Block::estimates, gps_drift, imu_drift).
#pragma once

#include "alidade/models/block.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

namespace alidade::models {

inline constexpr double kSimulatorDegree = std::numbers::pi / 180;

// One flight: parallel strips at one photo scale, centred on the area origin.
struct FlightSpec {
  double photo_scale = 5000;   // scale number (1:5000); ignored when flying_height_m > 0
  double flying_height_m = 0;  // above the mean terrain height; > 0 overrides photo_scale
  int strips = 3;              // parallel strips
  int photos_per_strip = 8;    // ignored when strip_length_m > 0
  double strip_length_m = 0;   // > 0: photos per strip = round(length / base) + 1
  double heading_rad = 90 * kSimulatorDegree;  // azimuth of the first strip, clockwise from north
  bool alternate_directions = true;            // strips flown back and forth
  double forward_overlap = 0.6;                // along-track overlap of neighbouring photos
  double side_overlap = 0.3;                   // across-track overlap of neighbouring strips
  int cross_strips = 0;  // strips flown across the block (heading + 90 deg), evenly spaced
  // Ground speed per strip in flight order (parallel strips, then cross
  // strips), cycled; empty only when exposure_interval_s > 0.
  std::vector<double> velocity_m_s{60.0};
  double exposure_interval_s = 0;  // > 0: every strip at velocity base / interval
};

enum class TiePattern {
  grid,       // a ground grid; each point measured in every photo that sees it
  strip_ends  // the grid points of the first and last model of each strip, measured
              // only in the first two and last two photos of each strip (ICC paper, section 3.2)
};

enum class ControlPattern { none, corners, grid };
enum class ControlKind { full, planimetric, height };  // 3D, X Y only, Z only

struct SimulationSpec {
  std::string title = "simulated block";
  std::uint32_t seed = 1;

  // Object frame of the block: FrameKind and utm_zone/northern or the local
  // origin (origin_lat/lon/h in rad, m).
  Frame frame;
  double area_lat_rad = 41.5 * kSimulatorDegree;  // centre of the area
  double area_lon_rad = 2.0 * kSimulatorDegree;

  // Camera: truth (c, principal point, Brown or Ebner) and the given one
  // (the block's nominal values). An empty `id` in camera_given: same as truth.
  Camera camera = [] {
    Camera c;
    c.id = "cam";
    c.c = 0.153;
    c.ebner_base = 0.23 / 3;
    return c;
  }();
  Camera camera_given;     // empty id: the truth
  double format_m = 0.23;  // square image format, side length

  std::vector<FlightSpec> flights{FlightSpec{}};
  double strip_gap_s = 120;  // time between the last exposure of a strip and the first of the next

  // Terrain: h = height + relief sin(2 pi e / wavelength) cos(2 pi n / wavelength).
  double terrain_height_m = 300;  // mean ellipsoidal height
  double terrain_relief_m = 50;   // amplitude
  double terrain_wavelength_m = 3000;

  // Random motion of the aircraft about its nominal line and attitude.
  double position_jitter_m = 5;                    // per axis
  double tilt_sigma_rad = 1.0 * kSimulatorDegree;  // omega and phi
  double crab_sigma_rad = 1.0 * kSimulatorDegree;  // kappa about the flight direction

  TiePattern tie_pattern = TiePattern::grid;
  double tie_spacing_m = 0;  // ground grid spacing; 0: half the base of the first flight
  ControlPattern control_pattern = ControlPattern::corners;
  ControlKind control_kind = ControlKind::full;
  double control_spacing_m = 0;  // grid pattern; 0: two bases of the first flight
  int check_points = 0;          // at random positions inside the control area

  // Observations that exist, and their noise (a priori sigmas of the block
  // too). add_noise = false leaves every observation at its prediction.
  bool with_gps = true;
  bool with_imu = true;
  bool add_noise = true;
  double image_sigma_m = 5e-6;
  double gps_sigma_m = 0.05;                        // per axis, physical (ENU)
  double imu_sigma_rad = 0.003 * kSimulatorDegree;  // roll, pitch, heading
  double control_sigma_m = 0.02;                    // per axis, physical (ENU)

  // Perturbation of the approximations around the truth (1 sigma).
  double approx_position_sigma_m = 1.0;
  double approx_angle_sigma_rad = 0.2 * kSimulatorDegree;
  double approx_point_sigma_m = 1.0;

  // True auxiliary parameters. Mount: lever arm (camera axes), boresight
  // (camera -> IMU omega, phi, kappa), synchronisation dt (s: the recorded
  // GPS position is the antenna's at the exposure plus v dt, gps_observation.hpp).
  Eigen::Vector3d lever_m_camera = Eigen::Vector3d(0, 0, 1.2);
  Eigen::Vector3d boresight_rad = Eigen::Vector3d::Zero();
  double sync_s = 0;
  // Given (nominal) mount values written to the block.
  Eigen::Vector3d lever_given_m_camera = Eigen::Vector3d(0, 0, 1.2);
  Eigen::Vector3d boresight_given_rad = Eigen::Vector3d::Zero();

  // GPS drift S + V (t - t0) and IMU drift D0 + D1 (t - t0): scope and the
  // values per scope (block: one entry used; strip: cycled over the strips in
  // flight order). Empty lists mean zero.
  DriftScope gps_drift_scope = DriftScope::none;
  std::vector<Eigen::Vector3d> gps_shift_m;       // frame axes
  std::vector<Eigen::Vector3d> gps_velocity_m_s;  // frame axes
  DriftScope imu_drift_scope = DriftScope::none;
  std::vector<Eigen::Vector3d> imu_offset_rad;  // roll, pitch, heading
  std::vector<Eigen::Vector3d> imu_rate_rad_s;

  // Datum transfer: shift x y z (m), scale, rotation x y z (rad).
  std::array<double, 7> datum{};

  // Empty when the spec can be simulated, otherwise what is wrong.
  std::string validate() const;
};

struct SimulationTruth {
  std::vector<std::array<double, 6>> photo_eo;  // per Block::photos: X Y Z (frame), omega phi kappa
  std::vector<Eigen::Vector3d> point_m;         // per Block::points, frame coordinates
  Camera camera;
  Eigen::Vector3d lever_m_camera = Eigen::Vector3d::Zero();
  Eigen::Vector3d boresight_rad = Eigen::Vector3d::Zero();
  double sync_s = 0;
  // Per scope, as problem_builder orders them (block: one; strip: per Block::strips).
  std::vector<Eigen::Vector3d> gps_shift_m, gps_velocity_m_s;
  std::vector<Eigen::Vector3d> imu_offset_rad, imu_rate_rad_s;
  std::array<double, 7> datum{};
  std::vector<double> strip_velocity_m_s;   // per Block::strips, ground speed
  std::vector<double> exposure_interval_s;  // per Block::strips
};

struct SimulatedBlock {
  Block block;
  SimulationTruth truth;
};

// Throws InputError (no file location) when spec.validate() is not empty.
SimulatedBlock simulate(const SimulationSpec& spec);

}  // namespace alidade::models
