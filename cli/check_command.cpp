// The `check` sub-command (see check_command.hpp).
#include "alidade/cli/check_command.hpp"
#include "alidade/cli/run_guarded.hpp"

#include "alidade/io/project/project_parser.hpp"
#include "alidade/models/checks/plausibility.hpp"
#include "alidade/models/photogrammetry/approximations.hpp"
#include "alidade/models/problem_builder.hpp"

#include <fmt/core.h>

#include <memory>
#include <string>

namespace alidade::cli {
namespace {

int run_check(const std::string& project) {
  models::Block block = io::parse_project(project);
  for (const models::Warning& warning : models::check_plausibility(block))
    fmt::print(stderr, "alidade check: warning: {}: {}\n", warning.check, warning.message);
  models::compute_approximations(block);
  const models::BlockProblem built = models::build_problem(block);
  const lsq::Problem& problem = built.problem;
  const auto components = problem.observation_component_count();
  const auto unknowns = problem.unknown_count();
  fmt::print("{}: {} photos, {} points, {} image, {} gps, {} imu observations\n", project,
             block.photos.size(), block.points.size(), block.images.size(), block.gps.size(),
             block.imu.size());
  fmt::print("observation components {}, unknowns {}, redundancy {}\n", components, unknowns,
             components - unknowns);
  if (components < unknowns) {
    fmt::print(stderr, "alidade check: {}: fewer observations than unknowns\n", project);
    return kBadInput;
  }
  return kSuccess;
}

}  // namespace

void add_check_command(CLI::App& app, Action& action) {
  auto project = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand(
      "check", "parse and validate a project (approximations and problem), without adjusting");
  command->add_option("project", *project, "PROJECT.adj")->required();
  command->callback([&action, project] {
    action = [project] { return run_guarded("check", [&] { return run_check(*project); }); };
  });
}

}  // namespace alidade::cli
