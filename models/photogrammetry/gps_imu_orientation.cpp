// Exterior orientation from GPS and IMU (see gps_imu_orientation.hpp).
#include "alidade/models/photogrammetry/gps_imu_orientation.hpp"

#include "alidade/models/geometry/frames.hpp"
#include "alidade/models/geometry/rotation.hpp"
#include "alidade/models/observations/gps_observation.hpp"
#include "alidade/models/observations/imu_observation.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <array>

namespace alidade::models {

namespace {

constexpr double kAttitudeStep_rad = 1e-13;
constexpr int kAttitudeMaxSteps = 5;
constexpr int kPositionSteps = 3;

bool all_observed(const std::array<bool, 3>& observed) {
  return observed[0] && observed[1] && observed[2];
}

// omega, phi, kappa of the camera from one IMU observation of all three angles.
Eigen::Vector3d attitude_rad(const models::Block& block, const models::Mount& mount,
                             const models::ImuObservation& imu, const Eigen::Vector3d& gps_m) {
  const Eigen::Matrix3d a = models::enu_from_attitude_axes(block.frame, gps_m);
  const Eigen::Matrix3d r =
      a.inverse() * models::ned_from_enu() * models::rotation_rph(imu.rph_rad) *
      models::rotation_opk(mount.boresight_rad) * models::camera_from_body_axes();
  ExteriorOrientation eo{0, 0, 0};
  const Eigen::Vector3d opk = models::opk_from_rotation(r);
  std::copy(opk.data(), opk.data() + 3, eo.begin() + 3);

  const models::ImuObservationModel model(block.frame, {true, true, true});
  const std::array<double, models::ImuObservationData::kSize> data =
      models::ImuObservationData{.rph_rad = imu.rph_rad, .elapsed_s = 0, .reference_m = gps_m}
          .to_array();
  const double zero[3] = {0, 0, 0};
  const double* blocks[4] = {eo.data(), mount.boresight_rad.data(), zero, zero};
  Eigen::Vector3d residual;
  Eigen::Matrix<double, 3, 6, Eigen::RowMajor> d_eo;
  double* jacobians[4] = {d_eo.data(), nullptr, nullptr, nullptr};
  for (int step = 0; step < kAttitudeMaxSteps; ++step) {
    if (!model.evaluate(data.data(), blocks, residual.data(), jacobians)) break;
    const Eigen::Vector3d correction = -d_eo.rightCols<3>().partialPivLu().solve(residual);
    for (int i = 0; i < 3; ++i) eo[3 + i] += correction(i);
    if (correction.norm() < kAttitudeStep_rad) break;
  }
  return {models::wrap_angle(eo[3]), models::wrap_angle(eo[4]), models::wrap_angle(eo[5])};
}

// X0 from the GPS observation given the attitude (file comment).
Eigen::Vector3d position_m(const models::Block& block, const models::Mount& mount,
                           const models::GpsObservation& gps, const Eigen::Vector3d& opk_rad,
                           const Eigen::Vector3d& velocity_m_s) {
  const models::GpsObservationModel model(block.frame);
  const std::array<double, models::GpsObservationData::kSize> data =
      models::GpsObservationData{
          .antenna_m = gps.position_m, .elapsed_s = 0, .velocity_m_s = velocity_m_s}
          .to_array();
  ExteriorOrientation eo{gps.position_m.x(), gps.position_m.y(), gps.position_m.z(),
                         opk_rad.x(),        opk_rad.y(),        opk_rad.z()};
  const double zero[7] = {0, 0, 0, 0, 0, 0, 0};
  const double* blocks[6] = {eo.data(),    mount.lever_m_camera.data(), zero, zero, zero,
                             &mount.sync_s};
  Eigen::Vector3d residual;
  for (int step = 0; step < kPositionSteps; ++step) {
    model.evaluate(data.data(), blocks, residual.data(), nullptr);
    for (int i = 0; i < 3; ++i) eo[i] -= residual(i);
  }
  return {eo[0], eo[1], eo[2]};
}

}  // namespace

std::vector<std::optional<ExteriorOrientation>> eo_from_gps_imu(const models::Block& block) {
  const int photos = static_cast<int>(block.photos.size());
  const std::vector<int> gps_of_photo = gps_observation_of_photo(block);
  const std::vector<std::vector<int>> photos_of_strip = photos_of_strip_in_time_order(block);
  std::vector<int> imu_of_photo(photos, -1);
  for (int k = 0; k < static_cast<int>(block.imu.size()); ++k)
    if (all_observed(block.imu[k].observed)) imu_of_photo[block.imu[k].photo] = k;
  std::vector<std::optional<ExteriorOrientation>> eo(photos);
  for (int p = 0; p < photos; ++p) {
    if (gps_of_photo[p] < 0 || imu_of_photo[p] < 0) continue;
    const auto& gps = block.gps[gps_of_photo[p]];
    if (!all_observed(gps.observed)) continue;  // no full antenna position: no X0
    const auto& mount = block.mounts[block.photos[p].mount];
    const Eigen::Vector3d opk =
        attitude_rad(block, mount, block.imu[imu_of_photo[p]], gps.position_m);
    const Eigen::Vector3d velocity_m_s =
        mount.sync_s == 0 ? Eigen::Vector3d::Zero()
                          : antenna_velocity_m_s(block, p, gps_of_photo, photos_of_strip);
    const Eigen::Vector3d x0 = position_m(block, mount, gps, opk, velocity_m_s);
    eo[p] = ExteriorOrientation{x0.x(), x0.y(), x0.z(), opk.x(), opk.y(), opk.z()};
  }
  return eo;
}

}  // namespace alidade::models
