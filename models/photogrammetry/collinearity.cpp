// Image observations evaluated one at a time (see collinearity.hpp).
#include "alidade/models/photogrammetry/collinearity.hpp"

#include "alidade/models/geometry/camera.hpp"
#include "alidade/models/geometry/frames.hpp"
#include "alidade/models/geometry/rotation.hpp"
#include "alidade/models/observations/image_observation.hpp"

namespace alidade::models {

using models::BrownCalibration;
using models::EbnerCalibration;

BlockCollinearity::BlockCollinearity(const models::Block& block) : block_(block) {
  for (const auto& camera : block.cameras) {
    if (camera.calibration == models::CalibrationModel::brown) {
      model_.push_back(std::make_shared<models::ImageObservationModel<BrownCalibration>>(
          block.frame, BrownCalibration{}));
      calibration_.push_back(
          {camera.c, camera.x0, camera.y0, camera.k1, camera.k2, camera.k3, camera.p1, camera.p2});
    } else {
      model_.push_back(std::make_shared<models::ImageObservationModel<EbnerCalibration>>(
          block.frame, EbnerCalibration{camera.ebner_base}));
      std::vector<double> v{camera.c, camera.x0, camera.y0};
      v.insert(v.end(), camera.ebner.begin(), camera.ebner.end());
      calibration_.push_back(std::move(v));
    }
  }
}

int BlockCollinearity::camera(int image) const {
  return block_.mounts[block_.photos[photo(image)].mount].camera;
}

Eigen::Vector3d BlockCollinearity::image_vector_m(int image) const {
  const int c = camera(image);
  const Eigen::Vector2d& xy_m = block_.images[image].xy_m;
  if (block_.cameras[c].calibration == models::CalibrationModel::brown)
    return models::image_vector(BrownCalibration{},
                                Eigen::Map<const BrownCalibration::Block>(calibration_[c].data()),
                                xy_m, nullptr);
  return models::image_vector(EbnerCalibration{block_.cameras[c].ebner_base},
                              Eigen::Map<const EbnerCalibration::Block>(calibration_[c].data()),
                              xy_m, nullptr);
}

ImageRay BlockCollinearity::ray(int image, const ExteriorOrientation& eo) const {
  const Eigen::Vector3d x0_m(eo[0], eo[1], eo[2]);
  Eigen::Matrix3d frame_from_camera = models::rotation_opk({eo[3], eo[4], eo[5]});
  if (block_.frame.kind == models::FrameKind::geocentric)
    frame_from_camera = models::local_level_at(x0_m).ecef_from_enu * frame_from_camera;
  return {x0_m, (frame_from_camera * image_vector_m(image)).normalized()};
}

std::optional<CollinearityResidual> BlockCollinearity::residual(
    int image, const ExteriorOrientation& eo, const Eigen::Vector3d& point_m) const {
  const int c = camera(image);
  CollinearityResidual out;
  const double* blocks[3] = {eo.data(), point_m.data(), calibration_[c].data()};
  double* jacobians[3] = {out.d_eo.data(), out.d_point.data(), nullptr};
  const models::ImageObservationData data{.xy_m = block_.images[image].xy_m};
  if (!model_[c]->evaluate(data.to_array().data(), blocks, out.residual_m.data(), jacobians))
    return std::nullopt;
  return out;
}

Eigen::Vector2d BlockCollinearity::sigma_m(int image) const {
  const Eigen::Vector2d& given = block_.images[image].sigma_m;
  const Eigen::Vector2d& fallback = block_.sigmas.image_m;
  return {given.x() < 0 ? fallback.x() : given.x(), given.y() < 0 ? fallback.y() : given.y()};
}

}  // namespace alidade::models
