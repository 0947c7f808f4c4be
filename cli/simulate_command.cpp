// The `simulate` sub-command (see simulate_command.hpp).
#include "alidade/cli/simulate_command.hpp"
#include "alidade/cli/output_directory.hpp"
#include "alidade/cli/run_guarded.hpp"

#include "alidade/io/formats/flight_files.hpp"
#include "alidade/io/formats/simulation_spec.hpp"
#include "alidade/io/formats/truth_json.hpp"
#include "alidade/io/project/project_writer.hpp"
#include "alidade/models/simulation/simulator.hpp"

#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <string>

namespace alidade::cli {
namespace {

struct SimulateArguments {
  std::string spec;
  std::string out;
};

int run_simulate(const SimulateArguments& arguments) {
  io::SimulationRequest request;
  models::SimulatedBlock simulated;
  const auto simulate = [&] {
    request = io::read_simulation_spec(arguments.spec);
    simulated = models::simulate(request.spec);
    return kSuccess;
  };
  const std::filesystem::path directory(arguments.out);
  OutputDirectory outputs("simulate", directory);
  const auto write = [&] {
    outputs.prepare();
    io::OutputSet& set = outputs.set();
    std::string flight_records;  // the trajectory and events records, with a trajectory
    if (request.trajectory_rate_hz)
      set.write_into([&](const std::filesystem::path& into) {
        flight_records = io::write_flight_files(simulated.block, into, *request.trajectory_rate_hz,
                                                request.trajectory_wander_rad);
      });
    set.write("project.adj", [&](std::ostream& out) {
      out << "# simulated by `alidade simulate " << arguments.spec << "`\n";
      if (flight_records.empty()) return io::write_project(simulated.block, out);
      io::write_project(io::without_trajectory_observations(simulated.block), out);
      out << flight_records;
    });
    set.write("truth.json", [&](std::ostream& out) {
      out << io::truth_json(simulated, request.spec.seed).dump(2) << '\n';
    });
    outputs.commit();
    return kSuccess;
  };
  if (const int status = run_guarded("simulate", simulate); status != kSuccess) return status;
  io::apply_request(request, simulated.block);
  if (const int status = run_guarded("simulate", write); status != kSuccess) return status;
  fmt::print("{} photos, {} points, {} image observations; written to {}\n",
             simulated.block.photos.size(), simulated.block.points.size(),
             simulated.block.images.size(), directory.string());
  return kSuccess;
}

}  // namespace

void add_simulate_command(CLI::App& app, Action& action) {
  auto arguments = std::make_shared<SimulateArguments>();
  CLI::App* command = app.add_subcommand(
      "simulate", "simulate a block from a spec file; writes project.adj and truth.json");
  command->add_option("spec", arguments->spec, "SPEC file of key = value lines")->required();
  command->add_option("--out", arguments->out, "output directory")->required();
  command->callback(
      [&action, arguments] { action = [arguments] { return run_simulate(*arguments); }; });
}

}  // namespace alidade::cli
