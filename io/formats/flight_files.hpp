// The flight data files of a simulated block (docs/simulation.md,
// "Trajectories"): the SBET trajectory through its exposures
// (models/simulation/simulated_trajectory.hpp) and the events file of its
// exposure times (io/formats/events_file.hpp, GPS time, 17 significant
// digits so that the times read back exactly), and the block as a project
// that reads them holds it.
#pragma once

#include "alidade/models/block.hpp"

#include <filesystem>
#include <string>

namespace alidade::io {

inline constexpr const char* kSimulatedTrajectoryFile = "trajectory.sbet";
inline constexpr const char* kSimulatedEventsFile = "events.txt";

// Writes DIR/trajectory.sbet (rate_hz, constant wander angle) and
// DIR/events.txt; returns the project records that refer to them.
std::string write_flight_files(const models::Block& block, const std::filesystem::path& directory,
                               double rate_hz, double wander_rad);

// The block without what the trajectory records give: no gps or imu
// records, no photo velocities.
models::Block without_trajectory_observations(models::Block block);

// The events file text of the block's photos.
std::string events_text(const models::Block& block);

}  // namespace alidade::io
