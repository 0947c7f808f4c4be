// COLMAP's cameras, poses and pixels in alidade's conventions
// (docs/colmap.md; docs/project-format.md "Conventions").
//
// Pixels. COLMAP's pixel (u, v) has its origin at the upper-left corner of
// the upper-left pixel, u right, v down. alidade's image coordinates have
// their origin at the image centre, x right, y up, in metres:
//   x = (u - W/2) s_x,   y = (H/2 - v) s_y,
// W x H the image size in pixels, s_x the pixel size given to the import and
// s_y = s_x fx / fy (PINHOLE and OPENCV may have fx != fy: the pixels are
// then taken as non-square, which represents the two focal lengths exactly).
// The camera: c = fx s_x, x0 = (cx - W/2) s_x, y0 = (H/2 - cy) s_y.
//
// Axes and pose. COLMAP's camera axes are x right, y down, z forward (the
// camera looks along +z); alidade's are x right, y up, z backwards (it looks
// along -z): camera_alidade = D camera_colmap with D = diag(1, -1, -1).
// COLMAP stores X_camera = R_cw X_world + t, so alidade's camera -> frame
// rotation and projection centre are
//   R = R_cw^T D,   X0 = -R_cw^T t,
// and back R_cw = D R^T, t = -R_cw X0.
//
// Distortion: a Brown fit (models/geometry/colmap_distortion.hpp) over a
// 21 x 21 grid of measured points covering the W x H format; the fit's RMS
// and largest misfit are reported in pixels.
#pragma once

#include "alidade/io/formats/colmap_model.hpp"
#include "alidade/models/block.hpp"
#include "alidade/models/geometry/colmap_distortion.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <optional>

namespace alidade::io {

// How one camera's pixels map onto alidade image coordinates.
struct ColmapPixelFrame {
  double width_px = 0, height_px = 0;
  double pixel_x_m = 0, pixel_y_m = 0;  // s_x, s_y

  Eigen::Vector2d image_m(const Eigen::Vector2d& pixel) const;
  Eigen::Vector2d pixel(const Eigen::Vector2d& image_m) const;
};

struct ConvertedCamera {
  models::Camera camera;  // id, c, x0, y0, Brown coefficients in SI
  ColmapPixelFrame frame;
  std::optional<models::DistortionFit> fit_px;  // the distortion fit, pixels; none when exact
};

// Throws models::InputError at `where` when the distortion cannot be
// inverted over the format.
ConvertedCamera camera_from_colmap(const ColmapCamera& camera, double pixel_m,
                                   const models::SourceLocation& where);

struct ExportedCamera {
  ColmapCamera camera;  // SIMPLE_PINHOLE without distortion, else OPENCV
  std::optional<models::DistortionFit> fit_px;
};

// An alidade Brown camera on a W x H pixel format of square pixels of
// `pixel_m` (its id is left 0).
ExportedCamera camera_to_colmap(const models::Camera& camera, const ColmapPixelFrame& frame);

// Projection centre (m, frame) and (omega, phi, kappa) of a COLMAP pose.
std::array<double, 6> eo_from_colmap(const Eigen::Quaterniond& rotation_camera_from_world,
                                     const Eigen::Vector3d& translation);
// COLMAP's pose (R_cw as a quaternion, t) of an exterior orientation.
std::pair<Eigen::Quaterniond, Eigen::Vector3d> colmap_from_eo(const std::array<double, 6>& eo);

}  // namespace alidade::io
