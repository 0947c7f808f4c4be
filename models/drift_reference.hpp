// The drift rules: which drift parameters a photo's GPS and IMU observations
// refer to, and the time they are referred to (docs/project-format.md,
// `gps_drift`, `imu_drift`, `strip`).
//
//  - Scope: `block` drifts are one set for the whole block (instance ID
//    `block`); `strip` drifts one set per strip (instance ID the strip's
//    ID), and every observed photo must belong to a strip; `none` keeps one
//    unused set at zero.
//  - Reference time t0: a strip's is the earliest (`t0=first`) or the mean
//    (`t0=mean`, the default) exposure time of its photos; the block's the
//    mean of all photos' exposure times; without drifts (`none`) t0 is 0,
//    and the unused drifts meet t itself. A drift enters an observation with
//    the elapsed time t - t0 of its photo (gps_observation.hpp,
//    imu_observation.hpp).
//
// The project reader resolves the strips' t0 with these rules, the simulator
// observes its truth with them and the problem builder forms the
// observations with them.
#pragma once

#include "alidade/models/block.hpp"

#include <string>
#include <vector>

namespace alidade::models {

// The drift instance IDs of `scope`: {"block"}, or the strips' IDs for
// `strip` (InputError at `where` when the block has no strips).
std::vector<std::string> drift_scope_names(const Block& block, DriftScope scope,
                                           const SourceLocation& where);

// Whether `scope` needs strips the block does not have.
bool drift_scope_lacks_strips(const Block& block, DriftScope scope);

// Strip::t0_s of every strip from its t0 mode and its photos' times (a
// strip's mode `given` keeps its t0). InputError at the strip when it has no
// photos.
void resolve_strip_reference_times(Block& block);

// The drift set and the elapsed time of a photo.
class DriftReference {
 public:
  explicit DriftReference(const Block& block);

  // Index of the photo's drift set among drift_scope_names(); InputError
  // at `where` (the observation) when drifts are per strip and the photo
  // belongs to none.
  int scope_index(DriftScope scope, const Photo& photo, const SourceLocation& where) const;
  // t0 of the photo's drift set, s (0 for `none`), and t - t0.
  double t0_s(DriftScope scope, const Photo& photo) const;
  double elapsed_s(DriftScope scope, const Photo& photo) const;
  // The block's reference time, s: the mean exposure time of its photos.
  double block_t0_s() const { return block_t0_s_; }

 private:
  const Block& block_;
  double block_t0_s_ = 0;
};

}  // namespace alidade::models
