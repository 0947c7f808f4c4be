// From a block to an lsq::Problem, and the estimates back.
//
// Parameter blocks and their names (docs/results.md), the families of the
// parameter catalogue (models/parameters/parameter_catalogue.hpp), which
// creates the auxiliary blocks (owner by owner, instance by instance) and
// writes their estimates back:
//   photo.ID            X Y Z omega phi kappa         free, fixed or weighted
//   point.ID            X Y Z                         free, fixed or weighted, eliminated (Schur)
//   camera.ID           c x0 y0 k1 k2 k3 p1 p2        (Brown) or c x0 y0 b1..b12 (Ebner)
//   mount.ID.lever      x y z
//   mount.ID.boresight  omega phi kappa
//   mount.ID            sync
//   gps_drift.SCOPE.shift / .velocity      x y z
//   imu_drift.SCOPE.offset / .rate         roll pitch heading
//   datum               shift.x shift.y shift.z scale rotation.x rotation.y rotation.z
// SCOPE is `block` or the strip ID (models/drift_reference.hpp). Auxiliary parameters start fixed
// at their given values (drifts and datum at zero) unless the `gps_drift`, `imu_drift`,
// `datum_transfer` records or `estimate NAME` free them; `sigma.NAME=` makes them weighted around
// the given value. A name that stops at a group (mount.m1.lever, datum.shift, camera.rmk) means all
// its components. Blocks the project does not use (drifts without a drift record, say) are held
// fixed at zero and marked unreported.
//
// Photos and points are free unless `fix` or `estimate ... sigma.NAME=`
// names them (models/photo_point_requests.hpp); with `datum free` one photo
// and one coordinate of another are held as the minimal datum of the free
// network (models/free_network.hpp).
//
// Observation groups (variance components), named by the kinds' descriptions
// (models/observations/observation_kind.hpp): image.CAMERA per camera, gps,
// imu, control, and calibration with a `calibration FILE weighted` record:
// its prior (models/observations/calibration_prior.hpp) frees the carried
// components it holds and observes them with the stored covariance. Check points and their image
// observations stay out of the adjustment. Photos and points need approximations (Photo::eo,
// Point::approx) before building: see models/photogrammetry/approximations.
#pragma once

#include "alidade/lsq/problem.hpp"
#include "alidade/models/block.hpp"
#include "alidade/models/free_network_datum.hpp"
#include "alidade/models/observations/observation_kind.hpp"

#include <vector>

namespace alidade::models {

struct ObservationSource {
  ObservationKind kind;
  int index;  // into Block::images, ::gps, ::imu, or the point index for control
};

struct BlockProblem {
  lsq::Problem problem;
  std::vector<lsq::BlockId> photo, point, camera;     // -1: not in the adjustment
  std::vector<lsq::BlockId> lever, boresight, sync;   // per mount
  std::vector<lsq::BlockId> gps_shift, gps_velocity;  // per scope (block: 1, strip: per strip)
  std::vector<lsq::BlockId> imu_offset, imu_rate;
  lsq::BlockId datum = -1;
  // The auxiliary blocks per family of the parameter catalogue
  // (models/parameters/parameter_catalogue.hpp), per instance of its owner
  // (-1: none); the vectors above name the ones the observations use.
  std::vector<std::vector<lsq::BlockId>> family_blocks;
  std::vector<bool> reported;                         // per lsq block
  std::vector<ObservationSource> source;              // per lsq observation
  std::vector<lsq::ObservationId> image_observation;  // per Block::images, -1 when left out
  std::vector<lsq::ObservationId> gps_observation, imu_observation;
  std::vector<lsq::ObservationId> control_observation;  // per point, -1 when none
  std::vector<lsq::GroupId> image_group;                // per camera
  lsq::GroupId gps_group = -1, imu_group = -1, control_group = -1;
  // `calibration FILE weighted`: the calibration prior and its group (-1: none)
  lsq::ObservationId calibration_observation = -1;
  lsq::GroupId calibration_group = -1;
  FreeNetworkDatum free_network;  // `datum free`: its minimal datum and chosen points
};

// Throws InputError (with the record's location) for what cannot be
// adjusted: a missing approximation, an unknown `estimate` name, a photo
// without a strip where drifts are per strip, a weighted calibration whose
// covariance is not positive definite or whose parameter an `estimate`
// request names too, a `fix` name neither a photo, a point nor a carried
// parameter.
BlockProblem build_problem(const Block& block);

// Copies the adjusted values into the block: photo eo, point approximations,
// camera, lever arm, boresight and sync.
void store_estimates(const BlockProblem& built, Block& block);

}  // namespace alidade::models
