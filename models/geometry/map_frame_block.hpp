// A UTM block (frame utm, model rigorous) as the same block in a Cartesian
// local tangent frame (frame local at the block centre), and the adjusted
// values back in UTM terms (models/geometry/map_frame.hpp).
//
// cartesian_block converts everything given in E N h into the local frame:
// photo approximations (position, and attitude relative to the grid at the
// photo: R_local = R_local_from_grid(p) R_grid), antenna velocities,
// GPS antenna positions, control and check point coordinates and tie point
// approximations. IMU attitudes are physical (relative to local level at the
// photo) and stay as observed. A priori sigmas in E N h axes become the
// sigmas of the diagonal of C_local = J^-1 C_utm J^-T, J = d(E, N, h)/d p_local:
// exact for equal sigmas in E and N (J is the point scale k times a
// rotation about the vertical, up to 1e-6), the usual case. A full
// covariance given with cov= becomes C_local = J^-1 C_utm J^-T itself,
// correlations included. A GPS or control
// observation must give all of E, N and h (a planimetric or height-only one
// has no Cartesian equivalent): an InputError otherwise.
//
// utm_estimates writes the adjusted photo orientations and point
// coordinates of the Cartesian block back into the UTM block in E N h and
// grid-relative attitudes; cameras and mounts are frame-free and copied.
#pragma once

#include "alidade/models/block.hpp"
#include "alidade/models/geometry/map_frame.hpp"

namespace alidade::models {

// The map frame of a utm block: origin at the centroid of its GPS positions,
// photo approximations and point coordinates, on the ellipsoid.
MapFrame block_map_frame(const Block& utm_block);

Block cartesian_block(const Block& utm_block, const MapFrame& map);

void utm_estimates(const Block& cartesian, const MapFrame& map, Block& utm_block);

// Photo attitude (omega, phi, kappa) relative to the grid at p_utm, from the
// one relative to the local frame, and back.
Eigen::Vector3d grid_attitude_from_local(const MapFrame& map, const Eigen::Vector3d& p_utm_m,
                                         const Eigen::Vector3d& opk_local_rad);
Eigen::Vector3d local_attitude_from_grid(const MapFrame& map, const Eigen::Vector3d& p_utm_m,
                                         const Eigen::Vector3d& opk_grid_rad);

}  // namespace alidade::models
