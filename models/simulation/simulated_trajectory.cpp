// Sampling a C^1 motion through a simulated block's exposures (see
// simulated_trajectory.hpp).
#include "alidade/models/simulation/simulated_trajectory.hpp"

#include "alidade/models/geometry/frames.hpp"
#include "alidade/models/geometry/rotation.hpp"
#include "alidade/models/simulation/rotation_vectors.hpp"
#include "alidade/models/trajectory/trajectory_frame.hpp"

#include <algorithm>
#include <cmath>

namespace alidade::models::simulation {

namespace {

struct Knot {
  double t_s = 0;
  int strip = -1;
  Eigen::Vector3d p_frame_m, v_frame_m_s;
  Eigen::Matrix3d ecef_from_body;
  Eigen::Vector3d w_body_rad_s = Eigen::Vector3d::Zero();
};

Knot knot_of(const Block& block, std::size_t photo, const GpsObservation& gps,
             const ImuObservation& imu) {
  const Photo& p = block.photos[photo];
  const bool full = gps.observed == std::array<bool, 3>{true, true, true} &&
                    imu.observed == std::array<bool, 3>{true, true, true};
  if (!full || !p.velocity_m_s)
    throw InputError({}, "a simulated trajectory needs full GPS, IMU and v= at every photo", p.id);
  const Geodetic g = geodetic_from_ecef(ecef_from_frame(block.frame, gps.position_m));
  return {p.t_s, p.strip, gps.position_m, *p.velocity_m_s,
          ecef_from_ned(g.lat_rad, g.lon_rad) * rotation_rph(imu.rph_rad)};
}

std::vector<Knot> knots_in_time_order(const Block& block) {
  std::vector<const GpsObservation*> gps(block.photos.size(), nullptr);
  std::vector<const ImuObservation*> imu(block.photos.size(), nullptr);
  for (const GpsObservation& o : block.gps) gps[static_cast<std::size_t>(o.photo)] = &o;
  for (const ImuObservation& o : block.imu) imu[static_cast<std::size_t>(o.photo)] = &o;
  std::vector<Knot> knots;
  for (std::size_t p = 0; p < block.photos.size(); ++p) {
    if (!gps[p] || !imu[p])
      throw InputError({}, "a simulated trajectory needs GPS and IMU at every photo",
                       block.photos[p].id);
    knots.push_back(knot_of(block, p, *gps[p], *imu[p]));
  }
  std::sort(knots.begin(), knots.end(), [](const Knot& a, const Knot& b) { return a.t_s < b.t_s; });
  return knots;
}

// Body rates from the neighbouring exposures of the same strip.
void set_angular_rates(std::vector<Knot>& knots) {
  for (std::size_t i = 0; i < knots.size(); ++i) {
    const bool has_prev = i > 0 && knots[i - 1].strip == knots[i].strip && knots[i].strip >= 0;
    const bool has_next =
        i + 1 < knots.size() && knots[i + 1].strip == knots[i].strip && knots[i].strip >= 0;
    const Knot& a = has_prev ? knots[i - 1] : knots[i];
    const Knot& b = has_next ? knots[i + 1] : knots[i];
    if (&a == &b) continue;
    knots[i].w_body_rad_s =
        log_rotation(a.ecef_from_body.transpose() * b.ecef_from_body) / (b.t_s - a.t_s);
  }
}

struct MotionState {
  Eigen::Vector3d p_frame_m, v_frame_m_s;
  Eigen::Matrix3d ecef_from_body;
};

MotionState between(const Knot& a, const Knot& b, double t_s) {
  const double h = b.t_s - a.t_s, s = (t_s - a.t_s) / h;
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2,
               h11 = s3 - s2;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s,
               d11 = 3 * s2 - 2 * s;
  MotionState out;
  out.p_frame_m =
      h00 * a.p_frame_m + h10 * h * a.v_frame_m_s + h01 * b.p_frame_m + h11 * h * b.v_frame_m_s;
  out.v_frame_m_s =
      (d00 * a.p_frame_m + d01 * b.p_frame_m) / h + d10 * a.v_frame_m_s + d11 * b.v_frame_m_s;
  const Eigen::Vector3d theta = log_rotation(a.ecef_from_body.transpose() * b.ecef_from_body);
  const Eigen::Vector3d r = h10 * h * a.w_body_rad_s + h01 * theta +
                            h11 * h * (right_jacobian_inverse(theta) * b.w_body_rad_s);
  out.ecef_from_body = a.ecef_from_body * exp_rotation(r);
  return out;
}

MotionState straight(const Knot& k, double t_s) {
  const double dt = t_s - k.t_s;
  return {k.p_frame_m + dt * k.v_frame_m_s, k.v_frame_m_s,
          k.ecef_from_body * exp_rotation(dt * k.w_body_rad_s)};
}

TrajectoryEpoch epoch_of(const Frame& frame, double t_s, const MotionState& m) {
  TrajectoryEpoch e;
  e.t_s = t_s;
  e.position = geodetic_from_ecef(ecef_from_frame(frame, m.p_frame_m));
  const Eigen::Matrix3d ecef_from_ned_here = ecef_from_ned(e.position.lat_rad, e.position.lon_rad);
  e.v_ned_m_s = ecef_from_ned_here.transpose() * ecef_velocity(frame, m.p_frame_m, m.v_frame_m_s);
  e.rph_rad = rph_from_matrix(ecef_from_ned_here.transpose() * m.ecef_from_body);
  return e;
}

}  // namespace

std::vector<TrajectoryEpoch> simulate_trajectory(const Block& block, double rate_hz,
                                                 double margin_s) {
  std::vector<Knot> knots = knots_in_time_order(block);
  if (knots.empty()) throw InputError({}, "a simulated trajectory needs photos");
  set_angular_rates(knots);
  const double first = std::floor((knots.front().t_s - margin_s) * rate_hz);
  const double last = std::ceil((knots.back().t_s + margin_s) * rate_hz);
  std::vector<TrajectoryEpoch> epochs;
  epochs.reserve(static_cast<std::size_t>(last - first) + 1);
  std::size_t segment = 0;  // knots[segment] is the last knot at or before t
  for (double k = first; k <= last; ++k) {
    const double t_s = k / rate_hz;
    while (segment + 1 < knots.size() && knots[segment + 1].t_s <= t_s) ++segment;
    const bool before = t_s < knots.front().t_s, after = segment + 1 == knots.size();
    const MotionState m = before  ? straight(knots.front(), t_s)
                          : after ? straight(knots.back(), t_s)
                                  : between(knots[segment], knots[segment + 1], t_s);
    epochs.push_back(epoch_of(block.frame, t_s, m));
  }
  return epochs;
}

}  // namespace alidade::models::simulation
