// Hermite position and geodesic attitude interpolation between two
// trajectory epochs (see trajectory_interpolation.hpp).
#include "alidade/models/trajectory/trajectory_interpolation.hpp"

#include "alidade/models/geometry/rotation.hpp"

#include <Eigen/Geometry>

namespace alidade::models {

namespace {

struct Endpoint {
  Eigen::Vector3d p_ecef_m;
  std::optional<Eigen::Vector3d> v_ecef_m_s;
  Eigen::Matrix3d ecef_from_body;
};

Endpoint endpoint(const TrajectoryEpoch& e) {
  const Eigen::Matrix3d ecef_from_ned_here = ecef_from_ned(e.position.lat_rad, e.position.lon_rad);
  Endpoint out{ecef_from_geodetic(e.position), std::nullopt,
               ecef_from_ned_here * rotation_rph(e.rph_rad)};
  if (e.v_ned_m_s) out.v_ecef_m_s = ecef_from_ned_here * *e.v_ned_m_s;
  return out;
}

void interpolate_position(const Endpoint& a, const Endpoint& b, double h, double s,
                          ExposureState& out) {
  if (!a.v_ecef_m_s || !b.v_ecef_m_s || h <= 0) {
    out.p_ecef_m = (1 - s) * a.p_ecef_m + s * b.p_ecef_m;
    out.v_ecef_m_s = h > 0 ? Eigen::Vector3d((b.p_ecef_m - a.p_ecef_m) / h)
                           : Eigen::Vector3d(a.v_ecef_m_s.value_or(Eigen::Vector3d::Zero()));
    return;
  }
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s;
  const double h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  out.p_ecef_m =
      h00 * a.p_ecef_m + h10 * h * *a.v_ecef_m_s + h01 * b.p_ecef_m + h11 * h * *b.v_ecef_m_s;
  // d/dt = (1/h) d/ds
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1;
  const double d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
  out.v_ecef_m_s =
      (d00 * a.p_ecef_m + d01 * b.p_ecef_m) / h + d10 * *a.v_ecef_m_s + d11 * *b.v_ecef_m_s;
}

template <class Vector>
std::optional<Vector> linear(const std::optional<Vector>& a, const std::optional<Vector>& b,
                             double s) {
  if (!a || !b) return std::nullopt;
  return Vector((1 - s) * *a + s * *b);
}

}  // namespace

Eigen::Matrix3d slerp_rotation(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b, double s) {
  const Eigen::Quaterniond qa(a), qb(b);
  return qa.slerp(s, qb).normalized().toRotationMatrix();
}

ExposureState interpolate_epochs(const TrajectoryEpoch& a, const TrajectoryEpoch& b, double t_s) {
  const double h = b.t_s - a.t_s;
  const double s = h > 0 ? (t_s - a.t_s) / h : 0.0;
  const Endpoint ea = endpoint(a), eb = endpoint(b);
  ExposureState out;
  interpolate_position(ea, eb, h, s, out);
  const Geodetic here = geodetic_from_ecef(out.p_ecef_m);
  const Eigen::Matrix3d ecef_from_body = slerp_rotation(ea.ecef_from_body, eb.ecef_from_body, s);
  out.rph_rad =
      rph_from_matrix(ecef_from_ned(here.lat_rad, here.lon_rad).transpose() * ecef_from_body);
  out.sigma_ned_m = linear(a.sigma_ned_m, b.sigma_ned_m, s);
  out.sigma_rph_rad = linear(a.sigma_rph_rad, b.sigma_rph_rad, s);
  return out;
}

}  // namespace alidade::models
