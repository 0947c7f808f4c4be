// Exterior orientation of photos from their GPS antenna position and IMU
// attitude (direct georeferencing of one exposure), with the mount's lever
// arm a, boresight R_mis = R(boresight omega, phi, kappa) and synchronisation
// dt as the block gives them, the GPS and IMU drifts zero and the datum
// transfer the identity: their values until an adjustment estimates them.
//
// Attitude, inverting models/observations/imu_observation.hpp: from
//     L = P_ned A R D R_mis^T,   L = Rz(heading) Ry(pitch) Rx(roll),
// with P_ned and D their own inverses,
//     R(omega, phi, kappa) = A^-1 P_ned L R_mis D,
// A = enu_from_attitude_axes(frame, X_GPS) evaluated, like the adjustment
// does, at the observed antenna position: identity (geocentric), the
// T^T J_geo^gc J_utm^geo R(mu) chain of the ICC paper, section 2.3 (utm), T^T(photo)
// T(origin) (local). In utm A is a rotation only up to about 1e-6
// (models/geometry/frames.hpp), so the angles of this R are refined by Newton steps on
// the IMU model's own residual until the step is below 1e-13 rad.
//
// Position, inverting models/observations/gps_observation.hpp:
//     X0 = X_GPS - L a - v dt,
// L = T(X0) R (geocentric), R(mu) R (utm, mu at the observed antenna
// position), R (local). T depends on X0 itself, so X0 <- X0 - residual is
// repeated from X0 = X_GPS; each step multiplies the error by the change of
// T per metre (1.6e-7 rad/m) times |a|, and three steps reach rounding.
// v is the antenna velocity: the photo's `v=`, or the central difference of
// the GPS positions of the neighbouring exposures of its strip, as the
// problem builder takes it (needed only when dt is not zero).
//
// A photo is oriented when it has a GPS observation of all three
// coordinates and an IMU observation of all three angles (the last of each
// when there are several, the GPS position the problem builder also takes as
// the IMU reference position). A GPS observation lacking a coordinate
// (planimetric or height only) does not give the antenna position, so its
// photo is not oriented here; its unobserved coordinates are never read.
#pragma once

#include "alidade/models/block.hpp"
#include "alidade/models/photogrammetry/collinearity.hpp"

#include <optional>
#include <vector>

namespace alidade::models {

// Per photo of the block: its exterior orientation from GPS and IMU, absent
// when the photo lacks a full GPS position or a full IMU attitude.
std::vector<std::optional<ExteriorOrientation>> eo_from_gps_imu(const models::Block& block);

}  // namespace alidade::models
