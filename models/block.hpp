// The block: everything a project describes, as plain data in SI units
// (metres, radians, seconds; image coordinates in metres), with references
// resolved to indices. The project parser (io) fills it, the simulator
// (models) generates it, and the problem builder (models) turns it into an
// lsq::Problem with the parameter names of docs/results.md.
//
// Frames and axes (docs/project-format.md "Conventions"): object coordinates are ECEF
// X Y Z (geocentric), E N h (utm) or E N U (local). Photo attitude
// (omega, phi, kappa) rotates camera vectors into the local-level ENU frame
// at the projection centre (geocentric) or into the frame's axes (utm, local).
// The lever arm is in camera axes; GPS drifts and control sigmas are in frame axes.
#pragma once

#include "alidade/models/input_error.hpp"

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace alidade::models {

enum class FrameKind { geocentric, utm, local };

// How the adjustment treats UTM coordinates (docs/map-frames.md):
//   rigorous: every observation equation is evaluated in a Cartesian local
//             tangent frame at the block centre (models/geometry/map_frame.hpp),
//             converted exactly from and back to E N h;
//   plane:    E N h are treated as Cartesian (the ICC paper's model: lever-arm
//             scale R(mu), the J matrices for the IMU).
enum class UtmModel { rigorous, plane };

struct Frame {
  FrameKind kind = FrameKind::local;
  int utm_zone = 0;                         // utm: 1..60
  bool northern = true;                     // utm: hemisphere
  UtmModel utm_model = UtmModel::rigorous;  // utm
  double origin_lat = 0;                    // local: origin latitude, rad
  double origin_lon = 0;                    // local: origin longitude, rad
  double origin_h = 0;                      // local: origin ellipsoidal height, m
};

// How one parameter component enters the adjustment.
enum class Estimation { fixed, free, weighted };

enum class CalibrationModel { brown, ebner };

struct Camera {
  std::string id;
  double c = 0;           // principal distance, m
  double x0 = 0, y0 = 0;  // principal point, m
  // Brown: k1 [m^-2], k2 [m^-4], k3 [m^-6], p1, p2 [m^-1]
  double k1 = 0, k2 = 0, k3 = 0, p1 = 0, p2 = 0;
  CalibrationModel calibration = CalibrationModel::brown;
  std::array<double, 12> ebner{};  // Ebner b1..b12, m (used when calibration == ebner)
  double ebner_base = 0;           // Ebner base b, m: spacing of the 3x3 grid of Gruber points
  SourceLocation where;
};

struct Mount {
  std::string id;
  int camera = -1;
  Eigen::Vector3d lever_m_camera = Eigen::Vector3d::Zero();  // GPS antenna offset, camera axes
  Eigen::Vector3d boresight_rad = Eigen::Vector3d::Zero();   // omega, phi, kappa camera->IMU
  double sync_s = 0;                                         // GPS/camera synchronisation offset dt
  SourceLocation where;
};

enum class StripT0 { first, mean, given };

struct Strip {
  std::string id;
  StripT0 t0_mode = StripT0::mean;
  double t0_s = 0;  // resolved reference time of drift parameters
  SourceLocation where;
};

struct Photo {
  std::string id;
  int mount = -1;
  int strip = -1;  // -1: belongs to no strip
  double t_s = 0;
  std::optional<std::array<double, 6>> eo;  // X, Y, Z (m), omega, phi, kappa (rad) approximation
  std::optional<Eigen::Vector3d> velocity_m_s;  // antenna velocity in frame axes
  SourceLocation where;
};

enum class PointKind { tie, control, check };

struct Point {
  std::string id;
  PointKind kind = PointKind::tie;
  std::optional<Eigen::Vector3d> approx;  // tie: optional approximation
  // control and check: given coordinates; a component not observed is false
  Eigen::Vector3d given = Eigen::Vector3d::Zero();
  std::array<bool, 3> observed{false, false, false};
  Eigen::Vector3d sigma_m = Eigen::Vector3d::Constant(-1);  // control; -1: group default; 0: fixed
  // control: full a priori covariance (cov=, frame axes, m^2) in place of sigma_m
  std::optional<Eigen::Matrix3d> covariance_m2;
  SourceLocation where;
};

struct ImageObservation {
  int photo = -1, point = -1;
  Eigen::Vector2d xy_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d sigma_m = Eigen::Vector2d::Constant(-1);  // -1: group default
  SourceLocation where;
};

struct GpsObservation {
  int photo = -1;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // antenna, frame coordinates
  std::array<bool, 3> observed{true, true, true};        // X, Y, Z; unobserved ones not read
  Eigen::Vector3d sigma_m = Eigen::Vector3d::Constant(-1);
  // full a priori covariance (cov=, frame axes, m^2) in place of sigma_m
  std::optional<Eigen::Matrix3d> covariance_m2;
  SourceLocation where;
};

struct ImuObservation {
  int photo = -1;
  Eigen::Vector3d rph_rad = Eigen::Vector3d::Zero();  // roll, pitch, heading
  std::array<bool, 3> observed{true, true, true};
  Eigen::Vector3d sigma_rad = Eigen::Vector3d::Constant(-1);
  // full a priori covariance (cov=, roll-pitch-heading, rad^2) in place of sigma_rad
  std::optional<Eigen::Matrix3d> covariance_rad2;
  SourceLocation where;
};

enum class DriftScope { none, block, strip };

struct GpsDrift {
  DriftScope scope = DriftScope::none;
  bool shift = false, velocity = false;
  SourceLocation where;
};

struct ImuDrift {
  DriftScope scope = DriftScope::none;
  bool offset = false, rate = false;
  std::array<bool, 3> angles{true, true, true};  // roll, pitch, heading
  SourceLocation where;
};

struct DatumTransfer {
  bool shift = false, scale = false, rotation = false;
  SourceLocation where;
};

// `estimate NAME` / `sigma.NAME=`: resolved by the problem builder, which
// knows every parameter name; an unknown name is an InputError at `where`.
struct EstimateRequest {
  std::string name;
  std::optional<double> sigma;  // SI units; absent: free
  SourceLocation where;
};

// `fix NAME...`: a photo, a point or one of their components (photo.ID,
// photo.ID.Y, point.ID, point.ID.Z) held at its given value; resolved by the
// problem builder like EstimateRequest.
struct FixRequest {
  std::string name;
  SourceLocation where;
};

// `datum free [points=all|ID,...]`: a free-network adjustment whose datum is
// given by inner constraints on the chosen points (docs/adjustment.md, "Free
// networks"); `points` empty means all points of the adjustment.
struct FreeNetwork {
  bool free = false;
  std::vector<std::string> points;
  SourceLocation where;
};

// The `sigma` record: per-component sigmas of the records that give none
// (image x, y; gps and control in frame axes; imu roll, pitch, heading).
struct DefaultSigmas {
  Eigen::Vector2d image_m = Eigen::Vector2d::Constant(5e-6);
  Eigen::Vector3d gps_m = Eigen::Vector3d::Constant(0.05);
  Eigen::Vector3d imu_rad = Eigen::Vector3d::Constant(0.003 * 3.14159265358979323846 / 180.0);
  Eigen::Vector3d control_m = Eigen::Vector3d::Constant(0.02);
  SourceLocation where;  // of the `sigma` record; line 0: none, the values above are built in
};

enum class Robust { off, huber, danish };

struct AdjustSettings {
  int iterations = 20;
  double tolerance = 1e-8;
  bool vce = false;
  bool snooping = false;
  double alpha = 0.001;
  double beta = 0.20;
  Robust robust = Robust::off;
  // Huber's k or the Danish c (robust=huber:K, danish:C; > 0 and finite);
  // absent: the function's default (lsq/robust_weights.hpp: k = 1.5, c = 3).
  std::optional<double> robust_constant;
  // A group losing a larger share of its observations to rejections is
  // warned about (models/pipeline/rejection_guard.hpp); 0 < share <= 1.
  double max_rejected_share = 0.2;
};

// `calibration FILE [use=camera,mount,sync] [weighted]` (docs/project-format.md):
// auxiliary parameters carried over from a stored result. Their values are
// already in the block's cameras and mounts; `weighted` keeps the stored
// result's covariance of them: the prior of the adjustment
// (models/observations/calibration_prior.hpp) and the precision of direct
// georeferencing.
struct CalibrationCarryOver {
  std::string file;                // the stored result.json
  std::vector<std::string> names;  // parameters taken, result.json names
  bool weighted = false;
  Eigen::MatrixXd covariance;  // weighted: sigma0^2 Q of the stored result, SI^2
  Eigen::VectorXd values;      // the stored estimates of `names`, SI
  SourceLocation where;
};

struct Block {
  std::string title;
  Frame frame;
  std::vector<Camera> cameras;
  std::vector<Mount> mounts;
  std::vector<Strip> strips;
  std::vector<Photo> photos;
  std::vector<Point> points;
  std::vector<ImageObservation> images;
  std::vector<GpsObservation> gps;
  std::vector<ImuObservation> imu;
  GpsDrift gps_drift;
  ImuDrift imu_drift;
  DatumTransfer datum;
  std::vector<EstimateRequest> estimates;
  std::vector<FixRequest> fixes;
  FreeNetwork free_network;
  DefaultSigmas sigmas;
  AdjustSettings adjust;
  std::optional<CalibrationCarryOver> calibration;
  // What the reading of the project did beyond its records, for the report
  // (e.g. the observations interpolated from a trajectory).
  std::vector<std::string> notes;
};

}  // namespace alidade::models
