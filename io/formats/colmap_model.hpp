// A COLMAP sparse model (cameras, images, points3D) as COLMAP 3.x stores it,
// in COLMAP's own conventions, and the camera models alidade converts.
//
// Conventions (COLMAP): a camera looks along +z of its frame, x right, y down;
// an image stores the world-to-camera rotation as the unit quaternion
// (qw, qx, qy, qz) and the translation t, X_camera = R(q) X_world + t; pixel
// coordinates have their origin at the upper-left corner of the upper-left
// pixel, x right, y down, pixel centres at +0.5. A points2D entry without a
// 3D point has point3D_id -1 (text) or 2^64 - 1 (binary); kNoPoint3D here.
// Camera parameters, in pixels (k and p are dimensionless: they apply to
// normalised coordinates):
//   SIMPLE_PINHOLE f cx cy           PINHOLE fx fy cx cy
//   SIMPLE_RADIAL  f cx cy k         RADIAL  f cx cy k1 k2
//   OPENCV         fx fy cx cy k1 k2 p1 p2
// Other COLMAP models are named by colmap_model_name() so that the reader
// can report them, and are rejected (colmap_parameter_count() returns 0).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace alidade::io {

inline constexpr std::int64_t kNoPoint3D = -1;

struct ColmapCamera {
  std::uint32_t id = 0;
  std::string model;                    // SIMPLE_PINHOLE, PINHOLE, SIMPLE_RADIAL, RADIAL or OPENCV
  std::uint64_t width = 0, height = 0;  // pixels
  std::vector<double> params;           // as listed above
};

struct ColmapPoint2D {
  Eigen::Vector2d xy_px = Eigen::Vector2d::Zero();
  std::int64_t point3d_id = kNoPoint3D;
};

struct ColmapImage {
  std::uint32_t id = 0;
  Eigen::Quaterniond rotation_camera_from_world = Eigen::Quaterniond::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // t: X_camera = R X_world + t
  std::uint32_t camera_id = 0;
  std::string name;
  std::vector<ColmapPoint2D> points2d;
};

struct ColmapTrackElement {
  std::uint32_t image_id = 0;
  std::uint32_t point2d_index = 0;
};

struct ColmapPoint3D {
  std::int64_t id = 0;
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();  // world
  std::array<std::uint8_t, 3> rgb{128, 128, 128};
  double error_px = 0;  // mean reprojection error of the track, pixels
  std::vector<ColmapTrackElement> track;
};

struct ColmapModel {
  // The files the model was read from, for messages (empty when not read).
  std::string cameras_file, images_file, points_file;
  std::vector<ColmapCamera> cameras;
  std::vector<ColmapImage> images;
  std::vector<ColmapPoint3D> points;
};

// The number of parameters of a supported model; 0 for any other name.
int colmap_parameter_count(std::string_view model);
// The name of COLMAP's model id (binary files), e.g. 4 -> OPENCV, 6 ->
// FULL_OPENCV; empty for an id COLMAP does not define.
std::string colmap_model_name(int model_id);

// What is wrong with a camera record (a model alidade does not convert, a
// parameter count that does not match, a size or a parameter that is not
// positive and finite where it must be), or empty when nothing is.
std::string colmap_camera_problem(const ColmapCamera& camera);

}  // namespace alidade::io
