// The a priori precision of direct georeferencing (see georeferencing_precision.hpp).
#include "alidade/models/photogrammetry/georeferencing_precision.hpp"

#include <Eigen/LU>

#include <unordered_map>
#include <utility>

namespace alidade::models {
namespace {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The columns of the carried calibration parameters: per lsq block, which of
// its components is which column of Sigma_cal.
class CalibrationColumns {
 public:
  CalibrationColumns(const lsq::Problem& problem, const Block& block) {
    if (!block.calibration || !block.calibration->weighted) return;
    const auto& carried = *block.calibration;
    std::unordered_map<std::string, int> column;
    for (size_t i = 0; i < carried.names.size(); ++i) column[carried.names[i]] = int(i);
    for (lsq::BlockId b = 0; b < problem.block_count(); ++b)
      for (int c = 0; c < problem.block_size(b); ++c)
        if (const auto it = column.find(problem.component_name(b, c)); it != column.end())
          columns_[b].push_back({c, it->second});
    covariance_ = carried.covariance;
  }
  Eigen::Index size() const { return covariance_.rows(); }
  const Eigen::MatrixXd& covariance() const { return covariance_; }
  // Adds block b's Jacobian columns (m x size of b) into the calibration columns of `out`.
  void scatter(lsq::BlockId b, const RowMajor& jacobian, Eigen::MatrixXd& out) const {
    const auto it = columns_.find(b);
    if (it == columns_.end()) return;
    for (const auto& [component, column] : it->second) out.col(column) += jacobian.col(component);
  }

 private:
  std::unordered_map<lsq::BlockId, std::vector<std::pair<int, int>>> columns_;
  Eigen::MatrixXd covariance_ = Eigen::MatrixXd::Zero(0, 0);
};

// One observation's Jacobians with respect to its photo, its point (images)
// and the carried parameters, and its a priori covariance.
struct Linearised {
  bool valid = false;
  Eigen::MatrixXd photo, point, calibration, covariance;
};

Linearised linearise(const lsq::Problem& problem, lsq::ObservationId o, lsq::BlockId photo,
                     lsq::BlockId point, const CalibrationColumns& calibration) {
  const auto blocks = problem.observation_blocks(o);
  const int m = problem.residual_size(o);
  std::vector<RowMajor> jacobians;
  std::vector<double*> pointers;
  for (const lsq::BlockId b : blocks) jacobians.emplace_back(m, problem.block_size(b));
  for (RowMajor& j : jacobians) pointers.push_back(j.data());
  std::vector<double> residual(m);
  Linearised out;
  out.photo = Eigen::MatrixXd::Zero(m, 6);
  out.point = Eigen::MatrixXd::Zero(m, 3);
  out.calibration = Eigen::MatrixXd::Zero(m, calibration.size());
  out.covariance = problem.covariance(o);
  out.valid = problem.evaluate(o, residual.data(), pointers.data());
  for (size_t k = 0; k < blocks.size(); ++k) {
    if (blocks[k] == photo) out.photo += jacobians[k];
    if (blocks[k] == point) out.point += jacobians[k];
    calibration.scatter(blocks[k], jacobians[k], out.calibration);
  }
  return out;
}

// What a photo's orientation owes to its GPS and IMU: G^-1, G^-1 H, Sigma_l.
struct PhotoSensitivity {
  Matrix6d g_inverse;
  Eigen::MatrixXd g_inverse_h;  // 6 x calibration size
  Matrix6d sigma_l;
};

// The GPS and IMU observation of each photo: the last of each that observes all components.
std::vector<std::pair<lsq::ObservationId, lsq::ObservationId>> sensor_observations(
    const Block& block, const BlockProblem& built) {
  std::vector<std::pair<lsq::ObservationId, lsq::ObservationId>> out(block.photos.size(), {-1, -1});
  const auto full = [](const std::array<bool, 3>& observed) {
    return observed[0] && observed[1] && observed[2];
  };
  for (size_t k = 0; k < block.gps.size(); ++k)
    if (full(block.gps[k].observed)) out[block.gps[k].photo].first = built.gps_observation[k];
  for (size_t k = 0; k < block.imu.size(); ++k)
    if (full(block.imu[k].observed)) out[block.imu[k].photo].second = built.imu_observation[k];
  return out;
}

std::optional<PhotoSensitivity> photo_sensitivity(const BlockProblem& built, int photo,
                                                  lsq::ObservationId gps, lsq::ObservationId imu,
                                                  const CalibrationColumns& calibration) {
  if (gps < 0 || imu < 0) return std::nullopt;
  const Linearised position = linearise(built.problem, gps, built.photo[photo], -1, calibration);
  const Linearised attitude = linearise(built.problem, imu, built.photo[photo], -1, calibration);
  if (!position.valid || !attitude.valid) return std::nullopt;
  Matrix6d g;
  g << position.photo, attitude.photo;
  Eigen::MatrixXd h(6, calibration.size());
  h << position.calibration, attitude.calibration;
  PhotoSensitivity out;
  out.sigma_l.setZero();
  out.sigma_l.topLeftCorner<3, 3>() = position.covariance;
  out.sigma_l.bottomRightCorner<3, 3>() = attitude.covariance;
  const Eigen::PartialPivLU<Matrix6d> lu(g);
  out.g_inverse = lu.inverse();
  out.g_inverse_h = out.g_inverse * h;
  return out;
}

Matrix6d photo_covariance(const PhotoSensitivity& s, const CalibrationColumns& calibration) {
  const Eigen::MatrixXd h_part =
      s.g_inverse_h * calibration.covariance() * s.g_inverse_h.transpose();
  return s.g_inverse * s.sigma_l * s.g_inverse.transpose() + h_part;
}

std::optional<Eigen::Matrix3d> point_covariance(
    const BlockProblem& built, int point,
    const std::vector<std::pair<int, lsq::ObservationId>>& rays,
    const std::vector<std::optional<PhotoSensitivity>>& photos,
    const CalibrationColumns& calibration) {
  Eigen::Matrix3d n = Eigen::Matrix3d::Zero();
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(3, calibration.size());
  std::unordered_map<int, Eigen::Matrix<double, 3, 6>> a_p_b;  // per photo: sum A^T P B
  for (const auto& [photo, o] : rays) {
    const Linearised ray =
        linearise(built.problem, o, built.photo[photo], built.point[point], calibration);
    if (!ray.valid || !photos[photo]) continue;
    const Eigen::MatrixXd a_p = ray.point.transpose() * ray.covariance.inverse();
    n += a_p * ray.point;
    auto [it, inserted] = a_p_b.try_emplace(photo, Eigen::Matrix<double, 3, 6>::Zero());
    it->second += a_p * ray.photo;
    t += a_p * (ray.calibration - ray.photo * photos[photo]->g_inverse_h);
  }
  if (a_p_b.size() < 2) return std::nullopt;
  Eigen::Matrix3d sigma_d = t * calibration.covariance() * t.transpose();
  for (const auto& [photo, sum] : a_p_b) {
    const Eigen::Matrix<double, 3, 6> s = sum * photos[photo]->g_inverse;
    sigma_d += s * photos[photo]->sigma_l * s.transpose();
  }
  const Eigen::Matrix3d n_inverse = n.inverse();
  return Eigen::Matrix3d(n_inverse + n_inverse * sigma_d * n_inverse);
}

}  // namespace

GeoreferencingPrecision georeferencing_precision(const Block& block, const BlockProblem& built,
                                                 const std::vector<bool>& oriented) {
  const CalibrationColumns calibration(built.problem, block);
  const auto sensors = sensor_observations(block, built);
  GeoreferencingPrecision out;
  std::vector<std::optional<PhotoSensitivity>> photos(block.photos.size());
  out.photo.resize(block.photos.size());
  for (size_t i = 0; i < block.photos.size(); ++i) {
    if (!oriented[i]) continue;
    photos[i] = photo_sensitivity(built, int(i), sensors[i].first, sensors[i].second, calibration);
    if (photos[i]) out.photo[i] = photo_covariance(*photos[i], calibration);
  }
  std::vector<std::vector<std::pair<int, lsq::ObservationId>>> rays(block.points.size());
  for (size_t k = 0; k < block.images.size(); ++k)
    if (built.image_observation[k] >= 0 && oriented[block.images[k].photo])
      rays[block.images[k].point].push_back({block.images[k].photo, built.image_observation[k]});
  out.point.resize(block.points.size());
  for (size_t q = 0; q < block.points.size(); ++q)
    if (built.point[q] >= 0)
      out.point[q] = point_covariance(built, int(q), rays[q], photos, calibration);
  return out;
}

}  // namespace alidade::models
