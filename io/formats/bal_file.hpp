// Bundle Adjustment in the Large (BAL) problem files, plain text or bzip2.
//
// Format (whitespace-separated; line breaks only matter for messages):
//   num_cameras num_points num_observations
//   num_observations x  "camera_index point_index x y"   (0-based, pixels)
//   num_cameras x 9 values: angle-axis w (3), translation t (3), f, k1, k2
//   num_points x 3 values: X, Y, Z
// and nothing after. Camera model and residual: models/observations/bal_camera_observation.hpp.
// A file starting with the bzip2 signature "BZh" is decompressed (libbz2).
//
// Errors throw models::InputError naming FILE:LINE and the offending token.
#pragma once

#include "alidade/lsq/problem.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace alidade::io {

struct BalObservation {
  int camera = 0;
  int point = 0;
  double x = 0, y = 0;  // measured pixel
};

struct BalProblem {
  std::string file;  // as given to the reader
  int camera_count = 0;
  int point_count = 0;
  std::vector<BalObservation> observations;
  std::vector<double> cameras;  // 9 per camera, in the file's order
  std::vector<double> points;   // 3 per point
};

// `file` names the source in error messages.
BalProblem parse_bal(std::string_view text, const std::string& file);
// A plain or bzip2-compressed file (by its first bytes, "BZh"), decompressed
// on `threads` threads (bzip2_decompression.hpp).
BalProblem read_bal_file(const std::filesystem::path& path, int threads = 1);

// The adjustment problem: block "camera.I" (w, t, f, k1, k2) per camera,
// reduced; block "point.J" (X, Y, Z) per point, eliminated (Schur
// complement); one BalCameraObservationModel observation per image point
// with sigma 1 pixel in both coordinates, all in one group "image", in the
// file's order. So v^T P v is the sum of squared pixel residuals, twice the
// cost that Ceres reports.
//
// Datum: a similarity transformation of the whole scene (rotation 3,
// translation 3, scale 1) changes no residual, so the free network has 7
// undetermined directions. They are removed by minimal constraints, which
// leave the minimum of v^T P v unchanged: camera 0's w and t are held fixed
// (rotation and translation), and so is one translation component of the
// camera j whose centre C_j = -R_j^T t_j lies farthest from C_0: scaling by
// s about C_0 moves t_j by -(s - 1) R_j (C_j - C_0), and the component with
// the largest |R_j (C_j - C_0)| is held (scale). With a single camera only
// camera 0's w and t are held.
lsq::Problem make_bal_problem(const BalProblem& bal);

}  // namespace alidade::io
