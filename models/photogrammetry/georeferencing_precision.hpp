// The a priori precision of direct georeferencing (ICC paper, section 3.1,
// Table 1): the covariance of each photo's exterior orientation from its GPS
// and IMU observations and, when the auxiliary parameters are carried
// weighted from a calibration (Block::calibration), their covariance; and
// the covariance of each forward-intersected point from its image
// observations and the orientations that carry it.
//
// Linearised at the georeferenced state, where the GPS and IMU residuals
// r = f(theta) - l of a photo vanish (cal: the carried parameters):
//   photo i:  G_i dEO_i + H_i dcal = dl_i,
//             G_i = d(r_gps, r_imu)/dEO_i (6 x 6), H_i = d(r_gps, r_imu)/dcal,
//             Sigma_EO_i = G_i^-1 (Sigma_l_i + H_i Sigma_cal H_i^T) G_i^-T;
//   point q from its rays k in photos i_k, A_k = dr_k/dp, B_k = dr_k/dEO,
//   C_k = dr_k/dcal, P_k the ray's weight, N = sum_k A_k^T P_k A_k:
//             dp = -N^-1 sum_k A_k^T P_k (B_k dEO_{i_k} + C_k dcal - dl_k),
//             Sigma_p = N^-1 + N^-1 (sum_i S_i Sigma_l_i S_i^T + T Sigma_cal T^T) N^-1,
//             S_i = sum_{k in i} A_k^T P_k B_k G_i^-1,
//             T   = sum_k A_k^T P_k (C_k - B_k G_{i_k}^-1 H_{i_k}).
// Sigma_l are the a priori covariances (sigma0 = 1): the precision that the
// sensors' sigmas promise and that the check points test. The Jacobians are
// the observation models' own (models/problem_builder.hpp), so the
// propagation holds in every frame the adjustment supports.
#pragma once

#include "alidade/models/block.hpp"
#include "alidade/models/problem_builder.hpp"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace alidade::models {

struct GeoreferencingPrecision {
  std::vector<std::optional<Eigen::Matrix<double, 6, 6>>> photo;  // per photo: X Y Z o p k
  std::vector<std::optional<Eigen::Matrix3d>> point;              // per point, frame axes
};

// `built` is the problem of `block` at the georeferenced state: Photo::eo
// holds the orientations from GPS and IMU (absent in `oriented`: not
// oriented), every point to propagate is a tie point at its intersection,
// and the images of the others are left out.
GeoreferencingPrecision georeferencing_precision(const Block& block, const BlockProblem& built,
                                                 const std::vector<bool>& oriented);

}  // namespace alidade::models
