// A simulated block's flight files (io/formats/flight_files.hpp) and the
// spec keys that ask for them: the events file gives back every exposure
// time exactly, the SBET file spans the exposures at the asked rate with the
// wander angle written, and bad rates name the spec line.
#include "alidade/io/formats/flight_files.hpp"

#include "alidade/io/formats/events_file.hpp"
#include "alidade/io/formats/sbet_file.hpp"
#include "alidade/io/formats/simulation_spec.hpp"
#include "io/formats/scratch_directory.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <numbers>

using namespace alidade;

TEST_CASE("flight files: spec keys, exact event times, the SBET span and wander",
          "[trajectory][simulation]") {
  const io::SimulationRequest request = io::parse_simulation_spec(
      "flight = 765, 2, 4, 0\ntrajectory_rate_hz = 200\ntrajectory_wander_deg = 30\n", "t.spec");
  REQUIRE(request.trajectory_rate_hz);
  CHECK(*request.trajectory_rate_hz == 200);
  CHECK(std::abs(request.trajectory_wander_rad - std::numbers::pi / 6) < 1e-15);
  const models::SimulatedBlock sim = models::simulate(request.spec);
  const testing::ScratchDirectory dir("flight-files");
  const std::string records =
      io::write_flight_files(sim.block, dir.path(), 200, std::numbers::pi / 6);
  CHECK(records == "trajectory trajectory.sbet format=sbet\nevents events.txt\n");
  const auto events = io::read_events_file(dir.path() / "events.txt", "events.txt");
  REQUIRE(events.size() == sim.block.photos.size());
  for (std::size_t i = 0; i < events.size(); ++i) {
    CHECK(events[i].photo == sim.block.photos[i].id);
    CHECK(events[i].t_gps_s == sim.block.photos[i].t_s);  // 17 digits round-trip
  }
  const io::SbetFile sbet(dir.path() / "trajectory.sbet", "trajectory.sbet");
  // Epochs on the 5 ms grid from a second before the first exposure to a
  // second after the last; the wander angle is value 11 of each record.
  CHECK(std::abs(sbet.time_s(1) - sbet.time_s(0) - 0.005) < 1e-9);
  double first = INFINITY, last = -INFINITY;
  for (const models::Photo& p : sim.block.photos) {
    first = std::min(first, p.t_s);
    last = std::max(last, p.t_s);
  }
  CHECK(sbet.time_s(0) <= first - 1);
  CHECK(sbet.time_s(sbet.size() - 1) >= last + 1);
  std::ifstream in(dir.path() / "trajectory.sbet", std::ios::binary);
  std::array<double, 17> record;
  in.read(reinterpret_cast<char*>(record.data()), sizeof record);
  CHECK(std::abs(record[10] - std::numbers::pi / 6) < 1e-15);
}

TEST_CASE("flight files: a trajectory rate below 1 Hz is an error at its line",
          "[trajectory][simulation]") {
  CHECK_THROWS_WITH(io::parse_simulation_spec("seed = 2\ntrajectory_rate_hz = 0.5\n", "t.spec"),
                    Catch::Contains("t.spec:2:") && Catch::Contains("at least 1 Hz"));
}
