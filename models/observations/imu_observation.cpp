// IMU attitude observation model (see imu_observation.hpp).
#include "alidade/models/observations/imu_observation.hpp"

#include "alidade/models/block.hpp"
#include "alidade/models/geometry/frames.hpp"
#include "alidade/models/geometry/rotation.hpp"
#include "alidade/models/observations/observation_kind.hpp"
#include "alidade/models/parameters/parameter_catalogue.hpp"

#include <cassert>
#include <cmath>

namespace alidade::models {

namespace {

int count(const std::array<bool, 3>& observed) {
  return int(observed[0]) + int(observed[1]) + int(observed[2]);
}

// Row-major 9-vector of a 3x3 matrix (the column order of rph_wrt_matrix).
Eigen::Matrix<double, 9, 1> row_major(const Eigen::Matrix3d& m) {
  Eigen::Matrix<double, 9, 1> v;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) v(3 * i + j) = m(i, j);
  return v;
}

}  // namespace

ImuObservationModel::ImuObservationModel(const Frame& frame, std::array<bool, 3> observed)
    : lsq::DynamicObservationModel(count(observed), {6, 3, 3, 3}, kDataSize),
      frame_(frame),
      observed_(observed) {
  assert(count(observed) > 0);
}

bool ImuObservationModel::evaluate(const double* data, const double* const* blocks,
                                   double* residual, double* const* jacobians) const {
  const Eigen::Map<const Eigen::Vector3d> observed_rad(data + ImuObservationData::kAnglesOffset);
  const double dt_s = data[ImuObservationData::kElapsedOffset];
  const Eigen::Map<const Eigen::Vector3d> reference_m(data + ImuObservationData::kReferenceOffset);
  const Eigen::Map<const Eigen::Vector3d> opk_rad(blocks[0] + 3);
  const Eigen::Map<const Eigen::Vector3d> boresight_rad(blocks[1]);
  const Eigen::Map<const Eigen::Vector3d> offset_rad(blocks[2]);
  const Eigen::Map<const Eigen::Vector3d> rate_rad_s(blocks[3]);

  // L = left R(omega, phi, kappa) right
  const Eigen::Matrix3d left = ned_from_enu() * enu_from_attitude_axes(frame_, reference_m);
  const Eigen::Matrix3d r_mis = rotation_opk(boresight_rad);
  const Eigen::Matrix3d right = camera_from_body_axes() * r_mis.transpose();
  const Eigen::Matrix3d r = rotation_opk(opk_rad);
  const Eigen::Matrix3d l = left * r * right;
  if (!(std::abs(l(2, 0)) < 1)) return false;

  const Eigen::Vector3d computed = rph_from_matrix(l) + offset_rad + rate_rad_s * dt_s;
  int row = 0;
  for (int a = 0; a < 3; ++a)
    if (observed_[a]) residual[row++] = wrap_angle(computed(a) - observed_rad(a));
  if (!jacobians) return true;

  const Eigen::Matrix<double, 3, 9> d_angles = rph_wrt_matrix(l);
  // Full 3-row Jacobians, then the observed rows are copied out.
  Eigen::Matrix<double, 3, 6> j_eo = Eigen::Matrix<double, 3, 6>::Zero();
  Eigen::Matrix3d j_boresight;
  const Eigen::Matrix3d j_offset = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d j_rate = Eigen::Matrix3d::Identity() * dt_s;
  const std::array<Eigen::Matrix3d, 3> d_r = rotation_opk_and_derivatives(opk_rad).d_r;
  const std::array<Eigen::Matrix3d, 3> d_mis = rotation_opk_and_derivatives(boresight_rad).d_r;
  const Eigen::Matrix3d left_r_d = left * r * camera_from_body_axes();
  for (int k = 0; k < 3; ++k) {
    j_eo.col(3 + k) = d_angles * row_major(left * d_r[k] * right);
    j_boresight.col(k) = d_angles * row_major(left_r_d * d_mis[k].transpose());
  }
  const std::array<const double*, 4> full{j_eo.data(), j_boresight.data(), j_offset.data(),
                                          j_rate.data()};
  const std::array<int, 4> cols{6, 3, 3, 3};
  for (int b = 0; b < 4; ++b) {
    if (!jacobians[b]) continue;
    // `full` matrices are column-major with 3 rows; the output is row-major.
    int out_row = 0;
    for (int a = 0; a < 3; ++a) {
      if (!observed_[a]) continue;
      for (int c = 0; c < cols[b]; ++c) jacobians[b][out_row * cols[b] + c] = full[b][c * 3 + a];
      ++out_row;
    }
  }
  return true;
}

}  // namespace alidade::models

// The description of IMU observations (observation_kind.hpp): the attitude
// roll, pitch, heading at an exposure (models/observations/imu_observation.hpp),
// the observed ones of each epoch, reported in arcsec; one group.
namespace alidade::models {
namespace {

constexpr const char* kComponents[] = {"roll", "pitch", "heading"};
const char* const kAuxiliary[] = {parameter_family(ParameterFamilyId::mount_boresight).pattern,
                                  parameter_family(ParameterFamilyId::imu_drift_offset).pattern,
                                  parameter_family(ParameterFamilyId::imu_drift_rate).pattern};

const ImuObservation* imu_at(const Block& block, int index) {
  return index >= 0 && index < static_cast<int>(block.imu.size())
             ? &block.imu[static_cast<std::size_t>(index)]
             : nullptr;
}

int photo_of(const Block& block, int index) {
  const ImuObservation* imu = imu_at(block, index);
  return imu ? imu->photo : -1;
}

int no_point(const Block&, int) {
  return -1;
}

std::vector<int> observed(const Block& block, int index) {
  std::vector<int> components;
  if (const ImuObservation* imu = imu_at(block, index))
    for (int c = 0; c < 3; ++c)
      if (imu->observed[c]) components.push_back(c);
  return components;
}

double observed_angle(const Block& block, int index, int c) {
  return block.imu[static_cast<std::size_t>(index)].rph_rad[c];
}

void set_observed_angle(Block& block, int index, int c, double value_rad) {
  block.imu[static_cast<std::size_t>(index)].rph_rad[c] = value_rad;
}

int data_size(const Block&, int) {
  return ImuObservationData::kSize;
}

}  // namespace

const ObservationKindInfo& imu_observation_kind() {
  static const ObservationKindInfo info{.name = "imu",
                                        .components = kComponents,
                                        .unit = Quantity::angle,
                                        .quantity = ObservedQuantity::attitude,
                                        .group = "imu",
                                        .auxiliary = kAuxiliary,
                                        .ray = false,
                                        .named_by_photo = true,
                                        .named_by_point = false,
                                        .photo = photo_of,
                                        .point = no_point,
                                        .observed = observed,
                                        .observed_value = observed_angle,
                                        .set_observed_value = set_observed_angle,
                                        .data_size = data_size};
  return info;
}

}  // namespace alidade::models
