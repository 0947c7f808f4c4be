// COLMAP's lens distortion and its conversion to and from alidade's Brown
// correction, in normalised image coordinates (image coordinates divided by
// the focal length: dimensionless).
//
// COLMAP (x right, y down) distorts the ideal normalised point (u, v):
//   r2 = u^2 + v^2, radial = k1 r2 + k2 r2^2
//   du = u radial + 2 p1 u v + p2 (r2 + 2 u^2)
//   dv = v radial + 2 p2 u v + p1 (r2 + 2 v^2)
// and the measured point is (u + du, v + dv) (SIMPLE_RADIAL: k1 only;
// RADIAL: k1, k2; OPENCV: k1, k2, p1, p2).
//
// alidade's Brown correction (models/geometry/camera.hpp) is evaluated at the
// measured point m (x right, y up) and gives the ideal point m - d(m). The two
// are not the same function family, so each direction is a linear least-
// squares fit over a grid of points covering the image format:
//   - brown_from_colmap: for every measured grid point m the ideal point is
//     found by inverting COLMAP's distortion (fixed-point iteration, to
//     1e-14), and k1 k2 k3 (and p1 p2 with tangential terms) minimise
//     sum |d(m) - (m - ideal)|^2;
//   - colmap_from_brown: for every measured grid point m the ideal point is
//     m - d(m) exactly, and k1 k2 p1 p2 minimise sum |D(ideal) - (m - ideal)|^2.
// Both return the fit's RMS and largest misfit over the grid (normalised
// units; times the focal length in pixels they are pixels).
#pragma once

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace alidade::models {

struct ColmapDistortion {  // COLMAP's OPENCV-type coefficients, dimensionless
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0;
};

struct BrownNormalised {  // Brown coefficients for a principal distance of 1
  double k1 = 0, k2 = 0, k3 = 0, p1 = 0, p2 = 0;
};

struct DistortionFit {
  double rms = 0;      // of |misfit| over the grid, normalised units
  double largest = 0;  // largest |misfit|, normalised units
};

// COLMAP's measured point of an ideal one (x right, y down).
Eigen::Vector2d colmap_distort(const ColmapDistortion& distortion, const Eigen::Vector2d& ideal);
// The ideal point of a measured one, or nullopt when the iteration does not
// converge (a distortion too strong to invert there).
std::optional<Eigen::Vector2d> colmap_undistort(const ColmapDistortion& distortion,
                                                const Eigen::Vector2d& measured);

// alidade's correction d(m) of a measured point (x right, y up).
Eigen::Vector2d brown_correction(const BrownNormalised& brown, const Eigen::Vector2d& measured);

// `grid_down` holds the measured grid points in COLMAP's axes (x right,
// y down); `tangential` fits p1, p2 as well (otherwise they stay 0).
struct BrownFromColmap {
  BrownNormalised brown;
  DistortionFit fit;
};
std::optional<BrownFromColmap> brown_from_colmap(const ColmapDistortion& distortion,
                                                 const std::vector<Eigen::Vector2d>& grid_down,
                                                 bool tangential);

struct ColmapFromBrown {
  ColmapDistortion distortion;
  DistortionFit fit;
};
ColmapFromBrown colmap_from_brown(const BrownNormalised& brown,
                                  const std::vector<Eigen::Vector2d>& grid_down);

// A grid of n x n points evenly covering the rectangle [x_min, x_max] x
// [y_min, y_max], corners included (n >= 2).
std::vector<Eigen::Vector2d> rectangle_grid(double x_min, double x_max, double y_min, double y_max,
                                            int n);

}  // namespace alidade::models
