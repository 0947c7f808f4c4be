// The image observations of a block evaluated one at a time with the
// block's cameras (calibration held at its given values), for space
// resection and forward intersection outside the adjustment.
//
//   image_vector_m(i): v = (x - x0 - dx, y - y0 - dy, -c), the image vector
//       of the measured point in camera axes, the distortion correction
//       (dx, dy) evaluated at the measured point (models/geometry/camera.hpp);
//   ray(i, eo): the projection centre X0 and the unit direction
//       d = R_c v / |v| in frame axes, R_c = T(X0) R(omega, phi, kappa) in frame
//       geocentric (T the local-level ENU -> ECEF rotation at X0), R(omega,
//       phi, kappa) in utm and local: the same camera -> frame rotation as
//       the collinearity model;
//   residual(i, eo, P): the collinearity residual computed - observed (2, m)
//       of models/observations/image_observation.hpp and its Jacobians with respect to
//       the exterior orientation (2 x 6) and the point (2 x 3); absent when
//       P is not in front of the camera.
#pragma once

#include "alidade/lsq/observation_model.hpp"
#include "alidade/models/block.hpp"

#include <Eigen/Core>

#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace alidade::models {

// X0, Y0, Z0 (m, frame coordinates), omega, phi, kappa (rad): Photo::eo.
using ExteriorOrientation = std::array<double, 6>;

struct ImageRay {
  Eigen::Vector3d centre_m;   // projection centre, frame coordinates
  Eigen::Vector3d direction;  // unit vector towards the point, frame axes
};

struct CollinearityResidual {
  Eigen::Vector2d residual_m;
  Eigen::Matrix<double, 2, 6, Eigen::RowMajor> d_eo;
  Eigen::Matrix<double, 2, 3, Eigen::RowMajor> d_point;
};

class BlockCollinearity {
 public:
  // Keeps a reference to `block`, which must outlive this object.
  explicit BlockCollinearity(const models::Block& block);

  const models::Block& block() const { return block_; }
  // The photo of image observation i.
  int photo(int image) const { return block_.images[image].photo; }

  Eigen::Vector3d image_vector_m(int image) const;
  ImageRay ray(int image, const ExteriorOrientation& eo) const;
  std::optional<CollinearityResidual> residual(int image, const ExteriorOrientation& eo,
                                               const Eigen::Vector3d& point_m) const;
  // A priori standard deviations of image observation i (m), the group
  // default where the record gives none.
  Eigen::Vector2d sigma_m(int image) const;

  // The camera of image observation i (index into Block::cameras), its
  // observation model and its calibration block (the given values).
  int camera(int image) const;
  const std::shared_ptr<const lsq::ObservationModel>& camera_model(int camera) const {
    return model_[camera];
  }
  const std::vector<double>& camera_calibration(int camera) const { return calibration_[camera]; }

 private:
  const models::Block& block_;
  std::vector<std::shared_ptr<const lsq::ObservationModel>> model_;  // per camera
  std::vector<std::vector<double>> calibration_;  // per camera: the model's calibration block
};

}  // namespace alidade::models
