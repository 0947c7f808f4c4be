// Positions and directions of the simulator's physical truth expressed in a
// block's frame: frame coordinates of a geodetic position, the Jacobian
// J = d(frame coordinates)/d(local-level ENU) by central differences through
// GeographicLib (independent of the analytic chains of
// models/geometry/frames.hpp), and the rotation of the photo attitude axes.
#pragma once

#include "alidade/models/block.hpp"
#include "alidade/models/geometry/frames.hpp"

#include <Eigen/Core>

namespace alidade::models::simulation {

Eigen::Vector3d frame_from_geodetic(const Frame& frame, const Geodetic& g);

// J at g; truncation and rounding about 5e-11 relative.
Eigen::Matrix3d frame_wrt_enu(const Frame& frame, const Geodetic& g);

// Rotation from local-level ENU into the axes of the photo attitude:
// identity for geocentric, else the orthogonal (polar) factor of J.
Eigen::Matrix3d attitude_axes_from_enu(const Frame& frame, const Eigen::Matrix3d& j);

}  // namespace alidade::models::simulation
