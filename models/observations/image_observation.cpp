// Collinearity observation model (see image_observation.hpp).
#include "alidade/models/observations/image_observation.hpp"

#include "alidade/models/block.hpp"
#include "alidade/models/geometry/frames.hpp"
#include "alidade/models/geometry/rotation_cache.hpp"
#include "alidade/models/observations/observation_kind.hpp"
#include "alidade/models/parameters/parameter_catalogue.hpp"

namespace alidade::models {

template <class Calibration>
bool ImageObservationModel<Calibration>::evaluate(const double* data, const double* const* blocks,
                                                  double* residual,
                                                  double* const* jacobians) const {
  using Base = lsq::SizedObservationModel<2, 2, 6, 3, Calibration::kSize>;
  const Eigen::Map<const Eigen::Vector2d> xy_m(data + ImageObservationData::kXyOffset);
  const Eigen::Map<const Eigen::Vector3d> x0_m(blocks[0]);
  const Eigen::Map<const Eigen::Vector3d> p_m(blocks[1]);
  const Eigen::Map<const typename Calibration::Block> calibration(blocks[2]);

  const RotationAndDerivatives& rotation = cached_rotation_opk_and_derivatives(blocks[0] + 3);
  const Eigen::Matrix3d& r = rotation.r;
  const Eigen::Vector3d d = p_m - x0_m;
  LocalLevel level;
  Eigen::Matrix3d r_c = r;  // camera -> object frame
  if (geocentric_) {
    level = local_level_at(x0_m);
    r_c = level.ecef_from_enu * r;
  }
  const Eigen::Vector3d u = r_c.transpose() * d;
  if (!(u(2) < 0)) return false;

  const bool want_calibration = jacobians && jacobians[2];
  Eigen::Matrix<double, 2, Calibration::kSize> d_correction;
  const Eigen::Vector2d correction =
      calibration_.correction(calibration, xy_m, want_calibration ? &d_correction : nullptr);
  const double c = calibration(0);
  const Eigen::Vector2d m(u(0) / u(2), u(1) / u(2));
  Eigen::Map<Eigen::Vector2d> v(residual);
  v = Eigen::Vector2d(calibration(1), calibration(2)) + correction - c * m - xy_m;
  if (!jacobians) return true;

  // d residual / d u
  Eigen::Matrix<double, 2, 3> d_u;
  d_u << 1, 0, -m(0), 0, 1, -m(1);
  d_u *= -c / u(2);
  if (jacobians[0]) {
    typename Base::template Jacobian<0> j(jacobians[0]);
    Eigen::Matrix3d du_dx0 = -r_c.transpose();
    if (geocentric_) {
      for (int i = 0; i < 3; ++i) du_dx0.col(i) += r.transpose() * level.d_ecef[i].transpose() * d;
    }
    j.template leftCols<3>() = d_u * du_dx0;
    const std::array<Eigen::Matrix3d, 3>& d_r = rotation.d_r;
    const Eigen::Vector3d d_level =
        geocentric_ ? Eigen::Vector3d(level.ecef_from_enu.transpose() * d) : d;
    for (int k = 0; k < 3; ++k) j.col(3 + k) = d_u * (d_r[k].transpose() * d_level);
  }
  if (jacobians[1]) {
    typename Base::template Jacobian<1> j(jacobians[1]);
    j = d_u * r_c.transpose();
  }
  if (want_calibration) {
    typename Base::template Jacobian<2> j(jacobians[2]);
    j = d_correction;
    j.col(0) -= m;
    j(0, 1) += 1;
    j(1, 2) += 1;
  }
  return true;
}

template class ImageObservationModel<BrownCalibration>;
template class ImageObservationModel<EbnerCalibration>;

}  // namespace alidade::models

// The description of image observations (observation_kind.hpp): the image
// coordinates x, y of a point in a photo (models/observations/image_observation.hpp),
// both always observed, reported in um; one group per camera.
namespace alidade::models {
namespace {

constexpr const char* kComponents[] = {"x", "y"};
const char* const kAuxiliary[] = {parameter_family(ParameterFamilyId::camera_brown).pattern};

const ImageObservation* image_at(const Block& block, int index) {
  return index >= 0 && index < static_cast<int>(block.images.size())
             ? &block.images[static_cast<std::size_t>(index)]
             : nullptr;
}

int photo_of(const Block& block, int index) {
  const ImageObservation* image = image_at(block, index);
  return image ? image->photo : -1;
}

int point_of(const Block& block, int index) {
  const ImageObservation* image = image_at(block, index);
  return image ? image->point : -1;
}

std::vector<int> observed(const Block&, int) {
  return {0, 1};
}

double measured(const Block& block, int index, int c) {
  return block.images[static_cast<std::size_t>(index)].xy_m[c];
}

void set_measured(Block& block, int index, int c, double value_m) {
  block.images[static_cast<std::size_t>(index)].xy_m[c] = value_m;
}

int data_size(const Block&, int) {
  return ImageObservationData::kSize;
}

}  // namespace

const ObservationKindInfo& image_observation_kind() {
  static const ObservationKindInfo info{.name = "image",
                                        .components = kComponents,
                                        .unit = Quantity::image_correction,
                                        .quantity = ObservedQuantity::image_coordinates,
                                        .group = "image",
                                        .auxiliary = kAuxiliary,
                                        .ray = true,
                                        .named_by_photo = true,
                                        .named_by_point = true,
                                        .photo = photo_of,
                                        .point = point_of,
                                        .observed = observed,
                                        .observed_value = measured,
                                        .set_observed_value = set_measured,
                                        .data_size = data_size};
  return info;
}

}  // namespace alidade::models
