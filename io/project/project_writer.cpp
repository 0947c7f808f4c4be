// Writes a block as a project file (see project_writer.hpp).
#include "alidade/io/project/project_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <optional>
#include <string>

namespace alidade::io {
namespace {

std::string number(double value) {
  return fmt::format("{}", value);
}

std::string vector(const double* values, int n) {
  std::string text;
  for (int i = 0; i < n; ++i) {
    if (i) text += ',';
    text += number(values[i]);
  }
  return text;
}

std::string vector(const Eigen::Vector3d& v) {
  return vector(v.data(), 3);
}

std::string quoted(std::string text) {
  std::replace(text.begin(), text.end(), '"', '\'');
  return "\"" + text + "\"";
}

// Sigma key of an observation: present when every component has its own sigma.
template <typename Vector>
std::string sigma_key(const Vector& sigma) {
  if ((sigma.array() < 0).any()) return {};
  return " sigma=" + vector(sigma.data(), static_cast<int>(sigma.size()));
}

// cov= of a record with its own full covariance: the upper triangle row by row.
std::string covariance_key(const std::optional<Eigen::Matrix3d>& covariance) {
  if (!covariance) return {};
  const Eigen::Matrix3d& c = *covariance;
  const double upper[6] = {c(0, 0), c(0, 1), c(0, 2), c(1, 1), c(1, 2), c(2, 2)};
  return " cov=" + vector(upper, 6);
}

// A group default of the sigma record: one value when the components agree.
template <typename Vector>
std::string default_sigma(const Vector& sigma) {
  if ((sigma.array() == sigma[0]).all()) return number(sigma[0]);
  return vector(sigma.data(), static_cast<int>(sigma.size()));
}

// The three values of a gps or imu record, `-` where not observed, and
// sigma= when every observed component has its own sigma (`-` for the others).
std::string observed_values(const Eigen::Vector3d& values, const Eigen::Vector3d& sigma,
                            const std::array<bool, 3>& observed) {
  std::string text;
  bool own_sigmas = true;
  for (int i = 0; i < 3; ++i) {
    text += ' ';
    text += observed[i] ? number(values[i]) : "-";
    if (observed[i] && sigma[i] < 0) own_sigmas = false;
  }
  if (own_sigmas) {
    text += " sigma=";
    for (int i = 0; i < 3; ++i) {
      if (i) text += ',';
      text += observed[i] ? number(sigma[i]) : "-";
    }
  }
  return text;
}

void write_header(const models::Block& block, std::ostream& out) {
  out << "units length=m image=m angle=rad time=s\n";
  if (!block.title.empty()) out << "title " << quoted(block.title) << '\n';
  const models::Frame& frame = block.frame;
  switch (frame.kind) {
    case models::FrameKind::geocentric:
      out << "frame geocentric\n";
      break;
    case models::FrameKind::utm:
      out << fmt::format("frame utm {}{}{}\n", frame.utm_zone, frame.northern ? 'N' : 'S',
                         frame.utm_model == models::UtmModel::plane ? " model=plane" : "");
      break;
    case models::FrameKind::local:
      out << fmt::format("frame local {} {} {}\n", number(frame.origin_lat),
                         number(frame.origin_lon), number(frame.origin_h));
      break;
  }
  const models::DefaultSigmas& s = block.sigmas;
  out << fmt::format("sigma image={} gps={} imu={} control={}\n", default_sigma(s.image_m),
                     default_sigma(s.gps_m), default_sigma(s.imu_rad), default_sigma(s.control_m));
}

void write_sensors(const models::Block& block, std::ostream& out) {
  for (const models::Camera& camera : block.cameras) {
    out << fmt::format("camera {} c={} x0={} y0={}", camera.id, number(camera.c), number(camera.x0),
                       number(camera.y0));
    if (camera.calibration == models::CalibrationModel::ebner) {
      out << " calibration=ebner base=" << number(camera.ebner_base);
      for (size_t i = 0; i < camera.ebner.size(); ++i)
        out << fmt::format(" b{}={}", i + 1, number(camera.ebner[i]));
    } else {
      out << fmt::format(" k1={} k2={} k3={} p1={} p2={}", number(camera.k1), number(camera.k2),
                         number(camera.k3), number(camera.p1), number(camera.p2));
    }
    out << '\n';
  }
  for (const models::Mount& mount : block.mounts)
    out << fmt::format("mount {} camera={} lever={} boresight={} sync={}\n", mount.id,
                       block.cameras[mount.camera].id, vector(mount.lever_m_camera),
                       vector(mount.boresight_rad), number(mount.sync_s));
  for (const models::Strip& strip : block.strips) {
    const std::string t0 = strip.t0_mode == models::StripT0::first  ? "first"
                           : strip.t0_mode == models::StripT0::mean ? "mean"
                                                                    : number(strip.t0_s);
    out << fmt::format("strip {} t0={}\n", strip.id, t0);
  }
  for (const models::Photo& photo : block.photos) {
    out << fmt::format("photo {} mount={}", photo.id, block.mounts[photo.mount].id);
    if (photo.strip >= 0) out << " strip=" << block.strips[photo.strip].id;
    out << " t=" << number(photo.t_s);
    if (photo.eo) out << " eo=" << vector(photo.eo->data(), 6);
    if (photo.velocity_m_s) out << " v=" << vector(*photo.velocity_m_s);
    out << '\n';
  }
}

std::string given_coordinates(const models::Point& point) {
  std::string text;
  for (int i = 0; i < 3; ++i) {
    text += ' ';
    text += point.observed[i] ? number(point.given[i]) : "-";
  }
  return text;
}

void write_points(const models::Block& block, std::ostream& out) {
  for (const models::Point& point : block.points) {
    switch (point.kind) {
      case models::PointKind::tie:
        out << "point " << point.id;
        if (point.approx)
          out << fmt::format(" {} {} {}", number(point.approx->x()), number(point.approx->y()),
                             number(point.approx->z()));
        break;
      case models::PointKind::control:
        out << "control " << point.id << given_coordinates(point) << sigma_key(point.sigma_m)
            << covariance_key(point.covariance_m2);
        break;
      case models::PointKind::check:
        out << "check " << point.id << given_coordinates(point);
        break;
    }
    out << '\n';
  }
}

void write_observations(const models::Block& block, std::ostream& out) {
  for (const models::ImageObservation& image : block.images)
    out << fmt::format("image {} {} {} {}{}\n", block.photos[image.photo].id,
                       block.points[image.point].id, number(image.xy_m.x()), number(image.xy_m.y()),
                       sigma_key(image.sigma_m));
  for (const models::GpsObservation& gps : block.gps)
    out << "gps " << block.photos[gps.photo].id
        << observed_values(gps.position_m, gps.sigma_m, gps.observed)
        << covariance_key(gps.covariance_m2) << '\n';
  for (const models::ImuObservation& imu : block.imu)
    out << "imu " << block.photos[imu.photo].id
        << observed_values(imu.rph_rad, imu.sigma_rad, imu.observed)
        << covariance_key(imu.covariance_rad2) << '\n';
}

std::string scope_name(models::DriftScope scope) {
  return scope == models::DriftScope::strip ? "strip" : "block";
}

void write_settings(const models::Block& block, std::ostream& out) {
  for (const models::EstimateRequest& request : block.estimates) {
    out << "estimate " << request.name;
    if (request.sigma) out << fmt::format(" sigma.{}={}", request.name, number(*request.sigma));
    out << '\n';
  }
  for (const models::FixRequest& fix : block.fixes) out << "fix " << fix.name << '\n';
  if (block.free_network.free) {
    std::string points;
    for (const std::string& id : block.free_network.points)
      points += (points.empty() ? "" : ",") + id;
    out << "datum free points=" << (points.empty() ? "all" : points) << '\n';
  }
  const models::GpsDrift& gps = block.gps_drift;
  if (gps.scope != models::DriftScope::none && (gps.shift || gps.velocity))
    out << fmt::format("gps_drift scope={} estimate={}\n", scope_name(gps.scope),
                       gps.shift && gps.velocity ? "shift,velocity"
                       : gps.shift               ? "shift"
                                                 : "velocity");
  const models::ImuDrift& imu = block.imu_drift;
  if (imu.scope != models::DriftScope::none && (imu.offset || imu.rate)) {
    static constexpr const char* kAngles[] = {"roll", "pitch", "heading"};
    std::string angles;
    for (int i = 0; i < 3; ++i) {
      if (!imu.angles[i]) continue;
      if (!angles.empty()) angles += ',';
      angles += kAngles[i];
    }
    out << fmt::format("imu_drift scope={} estimate={} angles={}\n", scope_name(imu.scope),
                       imu.offset && imu.rate ? "offset,rate"
                       : imu.offset           ? "offset"
                                              : "rate",
                       angles);
  }
  const models::DatumTransfer& datum = block.datum;
  if (datum.shift || datum.scale || datum.rotation) {
    std::string parts;
    if (datum.shift) parts += "shift";
    if (datum.scale) parts += std::string(parts.empty() ? "" : ",") + "scale";
    if (datum.rotation) parts += std::string(parts.empty() ? "" : ",") + "rotation";
    out << "datum_transfer estimate=" << parts << '\n';
  }
  const models::AdjustSettings& adjust = block.adjust;
  static constexpr const char* kRobust[] = {"off", "huber", "danish"};
  std::string robust = kRobust[static_cast<int>(adjust.robust)];
  if (adjust.robust != models::Robust::off && adjust.robust_constant)
    robust.append(":").append(number(*adjust.robust_constant));
  out << fmt::format(
      "adjust iterations={} tolerance={} vce={} snooping={} alpha={} beta={} "
      "robust={}{}\n",
      adjust.iterations, number(adjust.tolerance), adjust.vce ? "on" : "off",
      adjust.snooping ? "on" : "off", number(adjust.alpha), number(adjust.beta), robust,
      adjust.max_rejected_share == models::AdjustSettings{}.max_rejected_share
          ? std::string()
          : " max_rejected_share=" + number(adjust.max_rejected_share));
}

}  // namespace

void write_project(const models::Block& block, std::ostream& out) {
  write_header(block, out);
  write_sensors(block, out);
  write_points(block, out);
  write_observations(block, out);
  write_settings(block, out);
}

}  // namespace alidade::io
