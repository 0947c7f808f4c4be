// Writing a simulated block's trajectory and events (see flight_files.hpp).
#include "alidade/io/formats/flight_files.hpp"

#include "alidade/io/files/atomic_file.hpp"
#include "alidade/io/formats/sbet_file.hpp"
#include "alidade/models/simulation/simulated_trajectory.hpp"

#include <fmt/core.h>

#include <ostream>

namespace alidade::io {

std::string events_text(const models::Block& block) {
  std::string text = "# exposure events: photo, GPS seconds of the week\ntime_system gps\n";
  for (const models::Photo& photo : block.photos)
    text += fmt::format("{} {:.17g}\n", photo.id, photo.t_s);
  return text;
}

std::string write_flight_files(const models::Block& block, const std::filesystem::path& directory,
                               double rate_hz, double wander_rad) {
  const std::vector<models::TrajectoryEpoch> epochs =
      models::simulation::simulate_trajectory(block, rate_hz);
  write_sbet_file(directory / kSimulatedTrajectoryFile, epochs, wander_rad);
  const std::string events = events_text(block);
  write_file_atomically(directory / kSimulatedEventsFile,
                        [&](std::ostream& out) { out << events; });
  return fmt::format("trajectory {} format=sbet\nevents {}\n", kSimulatedTrajectoryFile,
                     kSimulatedEventsFile);
}

models::Block without_trajectory_observations(models::Block block) {
  block.gps.clear();
  block.imu.clear();
  for (models::Photo& photo : block.photos) photo.velocity_m_s.reset();
  return block;
}

}  // namespace alidade::io
