// A small aerial block built by hand with known truth, for the tests of
// models/photogrammetry/approximations and models/photogrammetry/direct_georeferencing.
//
// Geometry in level axes (e, n, u) about the block origin (41.5 N, 2 E,
// h = 0): strips along e, 1350 m apart, flown alternately east (kappa = 0)
// and west (kappa = pi); photos 900 m apart (60 % forward overlap) at
// u = 1700 m over flat ground at u = 200 m (flying height 1500 m); an RMK-like
// camera (c = 153 mm, 230 mm format, Brown distortion of up to about 15 um,
// i.e. 15 cm on the ground, so a test ignoring it fails); ground points on a
// 150 m grid, kept when at least two photos see them.
// Frame coordinates: local (e, n, u) directly; utm (E0 + e, N0 + n, u) with
// (E0, N0) the origin's UTM coordinates in zone 31 and the attitude taken in
// grid axes; geocentric: ECEF of the point of local coordinates (e, n, u)
// about the origin, the attitude re-expressed relative to local level at the
// projection centre, R = T(X0)^T T(origin) R_level.
// Observations are the models evaluated at the truth: the measured image
// point solves x = x_ideal + dx(x) (the correction at the measured point),
// iterated to rounding; GPS and IMU are models::GpsObservationModel and
// models::ImuObservationModel evaluated with observed values zero, so the
// residual is the prediction (the utm GPS model reads the observed position
// for its scale mu, so there the prediction is re-evaluated at itself).
#pragma once

#include "alidade/models/block.hpp"
#include "alidade/models/geometry/camera.hpp"
#include "alidade/models/geometry/frames.hpp"
#include "alidade/models/geometry/rotation.hpp"
#include "alidade/models/observations/gps_observation.hpp"
#include "alidade/models/observations/imu_observation.hpp"
#include "alidade/models/photogrammetry/collinearity.hpp"

#include <Eigen/Core>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace alidade::testing {

inline constexpr double kDeg = std::numbers::pi / 180;
inline constexpr double kGroundHeight_m = 200;
inline constexpr double kFlyingHeight_m = 1500;
inline constexpr double kBase_m = 900;
inline constexpr double kStripSpacing_m = 1350;
inline constexpr double kGridStep_m = 150;
inline constexpr double kHalfFormat_m = 0.115;
inline const char* const kFile = "block.adj";

struct BlockSpec {
  models::FrameKind frame = models::FrameKind::local;
  int strips = 1;
  int photos_per_strip = 4;
  double tilt_rad = 0.01;  // amplitude of the photos' omega and phi
  Eigen::Vector3d lever_m_camera{0.10, -0.05, 1.20};
  Eigen::Vector3d boresight_rad{0.0013, -0.0005, std::numbers::pi + 0.0004};
};

struct SyntheticBlock {
  models::Block block;
  std::vector<models::ExteriorOrientation> true_eo;  // per photo, frame coordinates and attitude
  std::vector<Eigen::Vector3d> true_point_m;         // per point, frame coordinates
  std::vector<Eigen::Vector3d> level_point_m;        // per point, level axes (e, n, u)
  std::vector<Eigen::Vector3d> level_centre_m;       // per photo, level axes (e, n, u)
};

// Source lines of the records: photo p at 100 + p, point q at 1000 + q.
inline models::SourceLocation photo_line(int p) {
  return {kFile, 100 + p};
}
inline models::SourceLocation point_line(int q) {
  return {kFile, 1000 + q};
}

inline models::Frame make_frame(models::FrameKind kind) {
  models::Frame f;
  f.kind = kind;
  f.utm_zone = 31;
  f.northern = true;
  f.origin_lat = 41.5 * kDeg;
  f.origin_lon = 2.0 * kDeg;
  f.origin_h = 0;
  return f;
}

class FrameMapping {
 public:
  explicit FrameMapping(const models::Frame& frame)
      : frame_(frame), origin_{frame.origin_lat, frame.origin_lon, frame.origin_h} {
    const auto utm = models::utm_from_geodetic({frame.utm_zone, frame.northern}, origin_.lat_rad,
                                               origin_.lon_rad);
    utm_origin_m_ = {utm.easting_m, utm.northing_m, 0};
  }

  Eigen::Vector3d point_m(const Eigen::Vector3d& level_m) const {
    switch (frame_.kind) {
      case models::FrameKind::local:
        return level_m;
      case models::FrameKind::utm:
        return utm_origin_m_ + level_m;
      case models::FrameKind::geocentric:
        return models::ecef_from_geodetic(models::geodetic_from_local(origin_, level_m));
    }
    return level_m;
  }

  // Attitude rotation (camera -> attitude axes) of a camera whose rotation
  // into the level axes is r_level and whose centre is x0_m (frame coordinates).
  Eigen::Matrix3d attitude(const Eigen::Matrix3d& r_level, const Eigen::Vector3d& x0_m) const {
    if (frame_.kind != models::FrameKind::geocentric) return r_level;
    return models::local_level_at(x0_m).ecef_from_enu.transpose() *
           models::ecef_from_enu(origin_.lat_rad, origin_.lon_rad) * r_level;
  }

 private:
  models::Frame frame_;
  models::Geodetic origin_;
  Eigen::Vector3d utm_origin_m_;
};

inline models::Camera make_camera() {
  models::Camera camera;
  camera.id = "rmk";
  camera.c = 0.153;
  camera.x0 = 1e-5;
  camera.y0 = -2e-5;
  camera.k1 = 5e-3;   // m^-2: 15 um at the format corner
  camera.k2 = -5e-2;  // m^-4
  camera.p1 = 2e-5;   // m^-1
  camera.p2 = -1e-5;
  camera.where = {kFile, 2};
  return camera;
}

// The measured image point of object vector u (camera axes): x = ideal + dx(x).
inline Eigen::Vector2d measured_point(const models::Camera& camera, const Eigen::Vector3d& u) {
  const Eigen::Vector2d ideal(camera.x0 - camera.c * u.x() / u.z(),
                              camera.y0 - camera.c * u.y() / u.z());
  models::BrownCalibration::Block calibration;
  calibration << camera.c, camera.x0, camera.y0, camera.k1, camera.k2, camera.k3, camera.p1,
      camera.p2;
  Eigen::Vector2d xy = ideal;
  // The correction changes by less than 1e-4 per unit change of xy, so each
  // step gains four digits: 5 steps reach rounding.
  for (int i = 0; i < 5; ++i)
    xy = ideal + models::BrownCalibration{}.correction(calibration, xy, nullptr);
  return xy;
}

// The antenna position the GPS model predicts for photo p with the mount's
// lever arm and synchronisation dt (antenna velocity `velocity_m_s`).
inline models::GpsObservation predicted_gps(
    const models::Frame& frame, const models::Mount& mount, int photo,
    const models::ExteriorOrientation& eo,
    const Eigen::Vector3d& velocity_m_s = Eigen::Vector3d::Zero()) {
  const models::GpsObservationModel model(frame);
  const double zero[7] = {0, 0, 0, 0, 0, 0, 0};
  const double* blocks[6] = {eo.data(),    mount.lever_m_camera.data(), zero, zero, zero,
                             &mount.sync_s};
  Eigen::Vector3d observed(eo[0], eo[1], eo[2]);
  for (int i = 0; i < 2; ++i) {
    const double data[7] = {observed.x(),     observed.y(),     observed.z(),    0,
                            velocity_m_s.x(), velocity_m_s.y(), velocity_m_s.z()};
    Eigen::Vector3d residual;
    model.evaluate(data, blocks, residual.data(), nullptr);
    observed += residual;
  }
  models::GpsObservation gps;
  gps.photo = photo;
  gps.position_m = observed;
  gps.where = {kFile, 3000 + photo};
  return gps;
}

inline models::ImuObservation predicted_imu(const models::Frame& frame, const models::Mount& mount,
                                            int photo, const models::ExteriorOrientation& eo,
                                            const Eigen::Vector3d& gps_m) {
  const models::ImuObservationModel model(frame, {true, true, true});
  const double zero[3] = {0, 0, 0};
  const double* blocks[4] = {eo.data(), mount.boresight_rad.data(), zero, zero};
  const double data[7] = {0, 0, 0, 0, gps_m.x(), gps_m.y(), gps_m.z()};
  models::ImuObservation imu;
  imu.photo = photo;
  model.evaluate(data, blocks, imu.rph_rad.data(), nullptr);
  imu.where = {kFile, 4000 + photo};
  return imu;
}

inline SyntheticBlock make_block(const BlockSpec& spec) {
  SyntheticBlock s;
  models::Block& b = s.block;
  b.frame = make_frame(spec.frame);
  const FrameMapping mapping(b.frame);
  b.cameras.push_back(make_camera());
  models::Mount mount;
  mount.id = "m1";
  mount.camera = 0;
  mount.lever_m_camera = spec.lever_m_camera;
  mount.boresight_rad = spec.boresight_rad;
  mount.where = {kFile, 3};
  b.mounts.push_back(mount);

  for (int strip = 0; strip < spec.strips; ++strip)
    for (int k = 0; k < spec.photos_per_strip; ++k) {
      const int p = static_cast<int>(b.photos.size());
      const Eigen::Vector3d level_m(k * kBase_m, strip * kStripSpacing_m,
                                    kGroundHeight_m + kFlyingHeight_m);
      const Eigen::Vector3d opk_level(spec.tilt_rad * std::sin(k + 1.3 * strip + 0.5),
                                      spec.tilt_rad * std::cos(1.7 * k + strip),
                                      strip % 2 == 0 ? 0 : std::numbers::pi);
      const Eigen::Vector3d x0_m = mapping.point_m(level_m);
      const Eigen::Vector3d opk =
          models::opk_from_rotation(mapping.attitude(models::rotation_opk(opk_level), x0_m));
      s.true_eo.push_back({x0_m.x(), x0_m.y(), x0_m.z(), opk.x(), opk.y(), opk.z()});
      s.level_centre_m.push_back(level_m);
      models::Photo photo;
      photo.id = std::to_string(p);
      photo.mount = 0;
      photo.t_s = 10.0 * p;
      photo.where = photo_line(p);
      b.photos.push_back(photo);
    }

  for (size_t p = 0; p < b.photos.size(); ++p) {
    b.gps.push_back(predicted_gps(b.frame, mount, static_cast<int>(p), s.true_eo[p]));
    b.imu.push_back(
        predicted_imu(b.frame, mount, static_cast<int>(p), s.true_eo[p], b.gps.back().position_m));
  }

  const double e_end = (spec.photos_per_strip - 1) * kBase_m + kBase_m;
  const double n_end = (spec.strips - 1) * kStripSpacing_m + kBase_m;
  for (double e = -kBase_m; e <= e_end + 1e-9; e += kGridStep_m)
    for (double n = -kBase_m; n <= n_end + 1e-9; n += kGridStep_m) {
      const Eigen::Vector3d level_m(e, n, kGroundHeight_m);
      const Eigen::Vector3d p_m = mapping.point_m(level_m);
      std::vector<models::ImageObservation> images;
      for (size_t p = 0; p < b.photos.size(); ++p) {
        const auto& eo = s.true_eo[p];
        const Eigen::Vector3d x0_m(eo[0], eo[1], eo[2]);
        Eigen::Matrix3d r_c = models::rotation_opk({eo[3], eo[4], eo[5]});
        if (b.frame.kind == models::FrameKind::geocentric)
          r_c = models::local_level_at(x0_m).ecef_from_enu * r_c;
        const Eigen::Vector3d u = r_c.transpose() * (p_m - x0_m);
        const Eigen::Vector2d xy = measured_point(b.cameras[0], u);
        if (std::abs(xy.x()) > kHalfFormat_m || std::abs(xy.y()) > kHalfFormat_m) continue;
        models::ImageObservation image;
        image.photo = static_cast<int>(p);
        image.xy_m = xy;
        images.push_back(image);
      }
      if (images.size() < 2) continue;
      const int q = static_cast<int>(b.points.size());
      models::Point point;
      point.id = "p" + std::to_string(q);
      point.where = point_line(q);
      b.points.push_back(point);
      s.true_point_m.push_back(p_m);
      s.level_point_m.push_back(level_m);
      for (auto& image : images) {
        image.point = q;
        image.where = {kFile, 5000 + static_cast<int>(b.images.size())};
        b.images.push_back(image);
      }
    }
  return s;
}

// Makes point q a control or check point given at its true coordinates.
inline void give_point(SyntheticBlock& s, int q, models::PointKind kind) {
  auto& point = s.block.points[q];
  point.kind = kind;
  point.given = s.true_point_m[q];
  point.observed = {true, true, true};
}

// Removes the GPS and IMU observations of photo p.
inline void remove_gps_imu(models::Block& block, int p) {
  std::erase_if(block.gps, [p](const models::GpsObservation& g) { return g.photo == p; });
  std::erase_if(block.imu, [p](const models::ImuObservation& i) { return i.photo == p; });
}

// Largest position (m) and angle (rad) difference between two orientations.
struct EoError {
  double position_m = 0;
  double angle_rad = 0;
};
inline EoError eo_error(const models::ExteriorOrientation& a,
                        const models::ExteriorOrientation& b) {
  EoError e;
  for (int i = 0; i < 3; ++i) e.position_m = std::max(e.position_m, std::abs(a[i] - b[i]));
  for (int i = 3; i < 6; ++i)
    e.angle_rad = std::max(e.angle_rad, std::abs(models::wrap_angle(a[i] - b[i])));
  return e;
}

inline const char* frame_name(models::FrameKind kind) {
  switch (kind) {
    case models::FrameKind::local:
      return "local";
    case models::FrameKind::utm:
      return "utm";
    case models::FrameKind::geocentric:
      return "geocentric";
  }
  return "?";
}

}  // namespace alidade::testing
