// GPS antenna observation model (see gps_observation.hpp).
#include "alidade/models/observations/gps_observation.hpp"

#include "alidade/models/block.hpp"
#include "alidade/models/geometry/frames.hpp"
#include "alidade/models/geometry/rotation.hpp"
#include "alidade/models/observations/observation_kind.hpp"
#include "alidade/models/parameters/parameter_catalogue.hpp"

#include <algorithm>
#include <cassert>

namespace alidade::models {

namespace {

constexpr std::array<int, 6> kBlockSizes{6, 3, 3, 3, 7, 1};

// Row-major 3 x N Jacobian (a column vector for N = 1, the same layout).
template <int N>
using FullJacobian =
    Eigen::Map<Eigen::Matrix<double, 3, N, N == 1 ? Eigen::ColMajor : Eigen::RowMajor>>;

int count(const std::array<bool, 3>& observed) {
  return int(observed[0]) + int(observed[1]) + int(observed[2]);
}

// The residual and Jacobians of all three components (the header's formula).
bool evaluate_full(const Frame& frame, const double* data, const double* const* blocks,
                   double* residual, double* const* jacobians) {
  const Eigen::Map<const Eigen::Vector3d> observed_m(data + GpsObservationData::kAntennaOffset);
  const double dt_s = data[GpsObservationData::kElapsedOffset];
  const Eigen::Map<const Eigen::Vector3d> velocity_m_s(data + GpsObservationData::kVelocityOffset);
  const Eigen::Map<const Eigen::Vector3d> x0_m(blocks[0]);
  const Eigen::Map<const Eigen::Vector3d> opk_rad(blocks[0] + 3);
  const Eigen::Map<const Eigen::Vector3d> lever_m_camera(blocks[1]);
  const Eigen::Map<const Eigen::Vector3d> shift_m(blocks[2]);
  const Eigen::Map<const Eigen::Vector3d> drift_m_s(blocks[3]);
  const Eigen::Map<const Eigen::Vector3d> datum_shift_m(blocks[4]);
  const double datum_scale = 1 + blocks[4][3];
  const Eigen::Map<const Eigen::Vector3d> datum_rotation_rad(blocks[4] + 4);
  const double sync_s = blocks[5][0];

  // L = frame_axes_from_attitude R: T (geocentric), R(mu) (utm) or identity (local).
  Eigen::Matrix3d frame_axes_from_attitude = Eigen::Matrix3d::Identity();
  LocalLevel level;
  if (frame.kind == FrameKind::geocentric) {
    level = local_level_at(x0_m);
    frame_axes_from_attitude = level.ecef_from_enu;
  } else if (frame.kind == FrameKind::utm) {
    const double mu = utm_lever_arm_scale({frame.utm_zone, frame.northern}, observed_m);
    frame_axes_from_attitude = Eigen::Vector3d(mu, mu, 1).asDiagonal();
  }
  const Eigen::Matrix3d r = rotation_opk(opk_rad);
  const Eigen::Matrix3d l = frame_axes_from_attitude * r;
  const Eigen::Matrix3d r_dt = rotation_opk(datum_rotation_rad);
  Eigen::Map<Eigen::Vector3d> v(residual);
  // The large terms (frame coordinates) are differenced first, so the small
  // ones keep their precision in the residual.
  v = (datum_scale * r_dt * x0_m - observed_m) + datum_scale * r_dt * (l * lever_m_camera) +
      datum_shift_m + shift_m + drift_m_s * dt_s + velocity_m_s * sync_s;
  if (!jacobians) return true;

  const Eigen::Matrix3d s_r_dt = datum_scale * r_dt;
  if (jacobians[0]) {
    FullJacobian<6> j(jacobians[0]);
    Eigen::Matrix3d dq_dx0 = Eigen::Matrix3d::Identity();
    if (frame.kind == FrameKind::geocentric) {
      const Eigen::Vector3d r_a = r * lever_m_camera;
      for (int i = 0; i < 3; ++i) dq_dx0.col(i) += level.d_ecef[i] * r_a;
    }
    j.leftCols<3>() = s_r_dt * dq_dx0;
    const std::array<Eigen::Matrix3d, 3> d_r = rotation_opk_and_derivatives(opk_rad).d_r;
    for (int k = 0; k < 3; ++k)
      j.col(3 + k) = s_r_dt * frame_axes_from_attitude * d_r[k] * lever_m_camera;
  }
  if (jacobians[1]) FullJacobian<3>{jacobians[1]} = s_r_dt * l;
  if (jacobians[2]) FullJacobian<3>{jacobians[2]}.setIdentity();
  if (jacobians[3]) FullJacobian<3>{jacobians[3]} = Eigen::Matrix3d::Identity() * dt_s;
  if (jacobians[4]) {
    FullJacobian<7> j(jacobians[4]);
    j.leftCols<3>().setIdentity();
    const Eigen::Vector3d q = x0_m + l * lever_m_camera;
    j.col(3) = r_dt * q;
    const std::array<Eigen::Matrix3d, 3> d_r_dt =
        rotation_opk_and_derivatives(datum_rotation_rad).d_r;
    for (int k = 0; k < 3; ++k) j.col(4 + k) = datum_scale * d_r_dt[k] * q;
  }
  if (jacobians[5]) FullJacobian<1>{jacobians[5]} = velocity_m_s;
  return true;
}

}  // namespace

template <int M>
GpsObservationModelOf<M>::GpsObservationModelOf(const Frame& frame, std::array<bool, 3> observed)
    : frame_(frame), observed_(observed) {
  assert(count(observed) == M);
}

template <int M>
bool GpsObservationModelOf<M>::evaluate(const double* data, const double* const* blocks,
                                        double* residual, double* const* jacobians) const {
  if constexpr (M == 3) {
    return evaluate_full(frame_, data, blocks, residual, jacobians);
  } else {
    // Full 3-row residual and Jacobians, then the observed rows are copied
    // out (all outputs are row-major, M or 3 rows).
    double full_residual[3];
    std::array<std::array<double, 3 * 7>, 6> full_jacobians;
    std::array<double*, 6> full{};
    for (int b = 0; b < 6; ++b)
      if (jacobians && jacobians[b]) full[b] = full_jacobians[b].data();
    if (!evaluate_full(frame_, data, blocks, full_residual, jacobians ? full.data() : nullptr))
      return false;
    int row = 0;
    for (int axis = 0; axis < 3; ++axis) {
      if (!observed_[axis]) continue;
      residual[row] = full_residual[axis];
      for (int b = 0; b < 6; ++b)
        if (full[b])
          for (int c = 0; c < kBlockSizes[b]; ++c)
            jacobians[b][row * kBlockSizes[b] + c] = full[b][axis * kBlockSizes[b] + c];
      ++row;
    }
    return true;
  }
}

template class GpsObservationModelOf<1>;
template class GpsObservationModelOf<2>;
template class GpsObservationModelOf<3>;

std::shared_ptr<lsq::ObservationModel> make_gps_observation_model(const Frame& frame,
                                                                  std::array<bool, 3> observed) {
  switch (count(observed)) {
    case 1:
      return std::make_shared<GpsObservationModelOf<1>>(frame, observed);
    case 2:
      return std::make_shared<GpsObservationModelOf<2>>(frame, observed);
    default:
      assert(count(observed) == 3);
      return std::make_shared<GpsObservationModelOf<3>>(frame, observed);
  }
}

std::vector<int> gps_observation_of_photo(const Block& block) {
  std::vector<int> gps_of_photo(block.photos.size(), -1);
  for (size_t g = 0; g < block.gps.size(); ++g)
    gps_of_photo[block.gps[g].photo] = static_cast<int>(g);
  return gps_of_photo;
}

std::vector<std::vector<int>> photos_of_strip_in_time_order(const Block& block) {
  std::vector<std::vector<int>> photos_of_strip(block.strips.size());
  for (size_t p = 0; p < block.photos.size(); ++p)
    if (block.photos[p].strip >= 0)
      photos_of_strip[block.photos[p].strip].push_back(static_cast<int>(p));
  for (auto& list : photos_of_strip)
    std::sort(list.begin(), list.end(),
              [&](int a, int b) { return block.photos[a].t_s < block.photos[b].t_s; });
  return photos_of_strip;
}

Eigen::Vector3d antenna_velocity_m_s(const Block& block, int photo,
                                     std::span<const int> gps_of_photo,
                                     const std::vector<std::vector<int>>& photos_of_strip) {
  const auto& p = block.photos[photo];
  if (p.velocity_m_s) return *p.velocity_m_s;
  if (p.strip < 0 || gps_of_photo[photo] < 0) return Eigen::Vector3d::Zero();
  const std::vector<int>& strip_photos = photos_of_strip[p.strip];
  const auto k = std::find(strip_photos.begin(), strip_photos.end(), photo) - strip_photos.begin();
  const int before = k > 0 ? strip_photos[k - 1] : photo;
  const int after = k + 1 < static_cast<long>(strip_photos.size()) ? strip_photos[k + 1] : photo;
  const double dt_s = block.photos[after].t_s - block.photos[before].t_s;
  if (before == after || dt_s == 0 || gps_of_photo[before] < 0 || gps_of_photo[after] < 0)
    return Eigen::Vector3d::Zero();
  const auto& gps_before = block.gps[gps_of_photo[before]];
  const auto& gps_after = block.gps[gps_of_photo[after]];
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (int c = 0; c < 3; ++c)
    if (gps_before.observed[c] && gps_after.observed[c])
      v[c] = (gps_after.position_m[c] - gps_before.position_m[c]) / dt_s;
  return v;
}

}  // namespace alidade::models

// The description of GPS observations (observation_kind.hpp): the antenna
// position X, Y, Z at an exposure (models/observations/gps_observation.hpp),
// the observed ones of each epoch, reported in m; one group.
namespace alidade::models {
namespace {

constexpr const char* kComponents[] = {"X", "Y", "Z"};
const char* const kAuxiliary[] = {parameter_family(ParameterFamilyId::mount_lever).pattern,
                                  parameter_family(ParameterFamilyId::gps_drift_shift).pattern,
                                  parameter_family(ParameterFamilyId::gps_drift_velocity).pattern,
                                  parameter_family(ParameterFamilyId::datum).pattern,
                                  parameter_family(ParameterFamilyId::mount_sync).pattern};

const GpsObservation* gps_at(const Block& block, int index) {
  return index >= 0 && index < static_cast<int>(block.gps.size())
             ? &block.gps[static_cast<std::size_t>(index)]
             : nullptr;
}

int photo_of(const Block& block, int index) {
  const GpsObservation* gps = gps_at(block, index);
  return gps ? gps->photo : -1;
}

int no_point(const Block&, int) {
  return -1;
}

std::optional<Eigen::Vector3d> antenna_position(const Block& block, int index) {
  const GpsObservation* gps = gps_at(block, index);
  return gps ? std::optional<Eigen::Vector3d>(gps->position_m) : std::nullopt;
}

std::vector<int> observed(const Block& block, int index) {
  std::vector<int> components;
  if (const GpsObservation* gps = gps_at(block, index))
    for (int c = 0; c < 3; ++c)
      if (gps->observed[c]) components.push_back(c);
  return components;
}

double observed_coordinate(const Block& block, int index, int c) {
  return block.gps[static_cast<std::size_t>(index)].position_m[c];
}

void set_observed_coordinate(Block& block, int index, int c, double value_m) {
  block.gps[static_cast<std::size_t>(index)].position_m[c] = value_m;
}

int data_size(const Block&, int) {
  return GpsObservationData::kSize;
}

}  // namespace

const ObservationKindInfo& gps_observation_kind() {
  static const ObservationKindInfo info{.name = "gps",
                                        .components = kComponents,
                                        .unit = Quantity::length,
                                        .quantity = ObservedQuantity::position,
                                        .group = "gps",
                                        .auxiliary = kAuxiliary,
                                        .ray = false,
                                        .named_by_photo = true,
                                        .named_by_point = false,
                                        .photo = photo_of,
                                        .point = no_point,
                                        .observed = observed,
                                        .observed_value = observed_coordinate,
                                        .set_observed_value = set_observed_coordinate,
                                        .data_size = data_size,
                                        .frame_position = antenna_position};
  return info;
}

}  // namespace alidade::models
