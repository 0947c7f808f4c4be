// Direct georeferencing and check-point comparison (ICC paper, section 3.1, Table 1, and
// section 3.2, Figure 10): ground coordinates from oriented photos by forward
// intersection, compared with given coordinates.
//
// direct_georeferencing(block): every photo with a GPS position of all three
// coordinates and a full IMU attitude is oriented from them and the block's known auxiliary
// parameters only (lever arm, boresight, synchronisation; drifts zero, datum
// the identity: models/photogrammetry/gps_imu_orientation.hpp), without any adjustment; every
// point is then forward intersected from these photos
// (models/photogrammetry/forward_intersection.hpp), and control and check points are compared
// with their given coordinates.
//
// intersect_check_points(block): after an adjustment, when Photo::eo holds
// the adjusted orientations (models::store_estimates), each check point is
// intersected from its image points in the photos that have an eo and
// compared with its given coordinates; check points never enter the
// adjustment (docs/project-format.md, "Conventions").
//
// Differences are given - intersected, in frame axes (m): E N h (utm), E N U
// (local), and for geocentric the ECEF difference rotated into local-level
// E N U at the given point, so that the components are always the X, Y, H
// of the ICC paper's Table 1. Components not given (`-`) are not compared:
// NaN, with `observed` false (in geocentric, where an unobserved ECEF
// coordinate has no east/north/height counterpart, such a point is not
// compared). A point that cannot be intersected has no difference, and
// `failure` says why; it is reported, never dropped. Their statistics are
// the result's (models/pipeline/checkpoint_statistics.hpp).
#pragma once

#include "alidade/models/block.hpp"
#include "alidade/models/photogrammetry/collinearity.hpp"

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace alidade::models {

struct PointDifference {
  int point = -1;                               // index into Block::points
  int rays = 0;                                 // image observations in oriented photos
  std::optional<Eigen::Vector3d> difference_m;  // given - intersected, see the file comment
  std::array<bool, 3> observed{false, false, false};
  std::string failure;  // why difference_m is absent
};

struct DirectGeoreferencing {
  std::vector<std::optional<ExteriorOrientation>> eo;   // per photo; absent without GPS/IMU
  std::vector<std::optional<Eigen::Vector3d>> point_m;  // per point, frame coordinates
  std::vector<PointDifference> control, check;
};

DirectGeoreferencing direct_georeferencing(const models::Block& block);

std::vector<PointDifference> intersect_check_points(const models::Block& block);

}  // namespace alidade::models
