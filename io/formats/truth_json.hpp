// truth.json of `alidade simulate`: the true values of a simulated block,
// in SI units (m, rad, s), keyed by the parameter names of result.json
// (docs/results.md) so that a script can compare them directly:
//   {"format": "alidade-truth/1", "seed": N,
//    "parameters": {"photo.ID.X": ..., "point.ID.Z": ..., "camera.ID.c": ...,
//                   "mount.m1.lever.x": ..., "mount.m1.boresight.kappa": ...,
//                   "mount.m1.sync": ..., "gps_drift.SCOPE.shift.x": ...,
//                   "imu_drift.SCOPE.rate.heading": ..., "datum.scale": ...},
//    "strips": [{"id": ..., "velocity_m_s": ..., "exposure_interval_s": ...}]}
// Drift entries exist for the truth's drift scope (none: no entries).
#pragma once

#include "alidade/models/simulation/simulator.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>

namespace alidade::io {

nlohmann::json truth_json(const models::SimulatedBlock& simulated, std::uint32_t seed);

}  // namespace alidade::io
