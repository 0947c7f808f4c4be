// The `adjust` sub-command (see adjust_command.hpp).
#include "cli/adjust_command.hpp"
#include "cli/factorization_option.hpp"
#include "cli/iteration_remark.hpp"
#include "cli/run_guarded.hpp"
#include "cli/thread_count.hpp"

#include "io/files/atomic_file.hpp"
#include "io/project/project_parser.hpp"
#include "io/report/report_text.hpp"
#include "io/report/residuals_csv.hpp"
#include "io/report/result_json.hpp"
#include "io/report/svg_plots.hpp"
#include "models/pipeline/adjust_block.hpp"

#include <fmt/core.h>

#include <filesystem>
#include <future>
#include <memory>
#include <string>

namespace alidade::cli {
namespace {

struct AdjustArguments {
  std::string project;
  std::string out;
  int threads = 0;
  lsq::Factorization factorization = lsq::Factorization::tree;
};

void print_iteration(const lsq::IterationInfo& info) {
  fmt::print(stderr, "{:3d}  sigma0 {:.4f}  max |dx|/sigma {:.2e}  lambda {:.1e}  {:6.3f} s{}\n",
             info.iteration, info.sigma0, info.max_correction_ratio, info.lambda, info.seconds,
             iteration_remark(info));
}

// vce=on: groups that kept their a priori factor, and factors that did not settle.
void warn_about_variance_components(const models::VarianceComponentResult& vce) {
  for (const auto& group : vce.kept)
    fmt::print(stderr,
               "alidade adjust: variance factor of {} not estimated: redundancy below {:.0f}, a "
               "priori factor kept\n",
               group, vce.minimum_redundancy);
  if (vce.estimated && !vce.settled)
    fmt::print(stderr,
               "alidade adjust: variance factors NOT settled after {} re-solves (a factor still "
               "changed by {:.1f} %)\n",
               vce.rounds, 100 * vce.largest_change);
}

// result.json on a second thread while residuals.csv, report.txt and the
// plots are written (the two largest files at once); its error, if any, is
// rethrown here.
void write_outputs(const models::AdjustmentResult& result, const std::filesystem::path& directory) {
  std::filesystem::create_directories(directory);
  auto json = std::async(std::launch::async, [&] {
    io::write_file_atomically(directory / "result.json",
                              [&](std::ostream& out) { io::write_result_json(result, out); });
  });
  io::write_file_atomically(directory / "residuals.csv",
                            [&](std::ostream& out) { io::write_residuals_csv(result, out); });
  io::write_file_atomically(directory / "report.txt",
                            [&](std::ostream& out) { io::write_report(result, out); });
  io::write_plots(result, directory);
  json.get();
}

int run_adjust(const AdjustArguments& arguments) {
  const int threads = thread_count("adjust", arguments.threads);
  const std::filesystem::path directory =
      arguments.out.empty() ? std::filesystem::path(arguments.project).replace_extension(".out")
                            : std::filesystem::path(arguments.out);
  models::AdjustmentResult result;
  const auto adjust = [&] {
    models::AdjustOptions options;
    options.project = arguments.project;
    options.threads = threads;
    options.factorization = arguments.factorization;
    options.on_iteration = print_iteration;
    result = models::adjust_block(io::parse_project(arguments.project), options);
    return kSuccess;
  };
  const auto write = [&] {
    write_outputs(result, directory);
    return kSuccess;
  };
  if (const int status = run_guarded("adjust", adjust); status != kSuccess) return status;
  if (const int status = run_guarded("adjust", write, kNotSolved); status != kSuccess)
    return status;
  fmt::print("sigma0 {:.4f}, redundancy {}, {} iterations; written to {}\n", result.summary.sigma0,
             result.summary.redundancy, result.summary.iterations, directory.string());
  warn_about_variance_components(result.variance_components);
  if (!result.summary.converged()) {
    fmt::print(stderr, "alidade adjust: not solved: {}\n", result.summary.message);
    return kNotSolved;
  }
  return kSuccess;
}

}  // namespace

void add_adjust_command(CLI::App& app, Action& action) {
  auto arguments = std::make_shared<AdjustArguments>();
  CLI::App* command = app.add_subcommand(
      "adjust", "adjust a project; writes result.json, residuals.csv, report.txt and SVG plots");
  command->add_option("project", arguments->project, "PROJECT.adj")->required();
  command->add_option("--out", arguments->out, "output directory (default: PROJECT.out)");
  command
      ->add_option("--threads", arguments->threads,
                   "threads of the adjustment (0: all processors; at most the processors)")
      ->check(CLI::NonNegativeNumber);
  add_factorization_option(*command, arguments->factorization);
  command->callback(
      [&action, arguments] { action = [arguments] { return run_adjust(*arguments); }; });
}

}  // namespace alidade::cli
