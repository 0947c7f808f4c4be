// The `adjust` sub-command (see adjust_command.hpp).
#include "alidade/cli/adjust_command.hpp"
#include "alidade/cli/calibration_options.hpp"
#include "alidade/cli/output_directory.hpp"
#include "alidade/cli/progress_printer.hpp"
#include "alidade/cli/run_guarded.hpp"
#include "alidade/cli/shared_options.hpp"
#include "alidade/cli/version.hpp"

#include "alidade/io/project/project_parser.hpp"
#include "alidade/io/report/estimates_csv.hpp"
#include "alidade/io/report/report_text.hpp"
#include "alidade/io/report/residuals_csv.hpp"
#include "alidade/io/report/result_json.hpp"
#include "alidade/io/report/svg_plots.hpp"
#include "alidade/models/pipeline/adjust_block.hpp"
#include "alidade/models/pipeline/run_record.hpp"

#include <fmt/core.h>

#include <filesystem>
#include <future>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace alidade::cli {
namespace {

struct AdjustArguments {
  std::string project;
  std::string out;
  int threads = 0;
  lsq::Factorization factorization = lsq::Factorization::tree;
  bool ray_fan = false;                // block_layout.svg with the ray fan
  std::vector<std::string> no_detail;  // groups whose observations result.json leaves out
  CalibrationArguments calibration;
};

// The command as run: "alidade adjust PROJECT --out DIR --threads N --factorization F".
models::RunInformation run_information(const AdjustArguments& arguments) {
  models::RunInformation run;
  run.version = kVersion;
  run.started_utc = models::utc_now_iso8601();
  run.command_line = "alidade adjust " + arguments.project;
  if (!arguments.out.empty()) run.command_line += " --out " + arguments.out;
  const bool cholmod = arguments.factorization == lsq::Factorization::cholmod;
  run.command_line += fmt::format(" --threads {} --factorization {}", arguments.threads,
                                  cholmod ? "cholmod" : "tree");
  if (arguments.ray_fan) run.command_line += " --ray-fan";
  run.command_line += calibration_command_line(arguments.calibration);
  for (const std::string& group : arguments.no_detail) run.command_line += " --no-detail " + group;
  return run;
}

// Every warning of the run (models/checks/warning.hpp), one line each.
void print_warnings(const models::Warnings& warnings) {
  for (const models::Warning& warning : warnings)
    fmt::print(stderr, "alidade adjust: warning: {}: {}\n", warning.check, warning.message);
}

// vce=on: factors that did not settle (groups that kept theirs are warnings of the result).
void warn_about_variance_components(const models::VarianceComponentResult& vce) {
  if (vce.estimated && !vce.settled)
    fmt::print(stderr,
               "alidade adjust: variance factors NOT settled after {} re-solves (a factor still "
               "changed by {:.1f} %)\n",
               vce.rounds, 100 * vce.largest_change);
}

// The output set of an adjustment (docs/command-line.md, "Output files"):
// result.json on a second thread while the other files are written (the two
// largest files at once); its error, if any, is rethrown here.
void write_outputs(const models::AdjustmentResult& result, io::OutputSet& set,
                   const io::PlotOptions& plots, const io::ResultJsonOptions& json_options) {
  auto json = std::async(std::launch::async, [&] {
    set.write("result.json",
              [&](std::ostream& out) { io::write_result_json(result, out, json_options); });
  });
  set.write("residuals.csv", [&](std::ostream& out) { io::write_residuals_csv(result, out); });
  set.write("eo.csv", [&](std::ostream& out) { io::write_eo_csv(result, out); });
  set.write("points.csv", [&](std::ostream& out) { io::write_points_csv(result, out); });
  set.write("report.txt", [&](std::ostream& out) { io::write_report(result, out); });
  set.write_into([&](const std::filesystem::path& into) { io::write_plots(result, into, plots); });
  json.get();
}

models::ProgressCallback progress_of(ProgressPrinter& printer) {
  return [&printer](const models::ProgressEvent& event) { printer.phase(event); };
}

// Reads the project, prepares the output directory (an unwritable one is
// found before the adjustment runs) and adjusts, every phase timed in the
// result and on stderr.
models::AdjustmentResult read_and_adjust(const AdjustArguments& arguments, int threads,
                                         ProgressPrinter& printer, OutputDirectory& outputs) {
  models::AdjustOptions options;
  options.project = arguments.project;
  options.threads = threads;
  options.factorization = arguments.factorization;
  options.on_iteration = [&printer](const lsq::IterationInfo& info) { printer.iteration(info); };
  options.on_progress = progress_of(printer);
  std::vector<models::PhaseTime> reading;
  models::Block block =
      models::Progress(options.on_progress, reading).phase("reading the project", [&] {
        models::Block parsed = io::parse_project(arguments.project, threads);
        carry_command_line_calibration(arguments.calibration, arguments.project, parsed);
        return parsed;
      });
  outputs.prepare();
  models::AdjustmentResult result = models::adjust_block(std::move(block), options);
  result.phases.insert(result.phases.begin(), reading.begin(), reading.end());
  result.phase_totals = models::phase_totals(result.phases);
  return result;
}

// The closing line on stdout, and the exit status.
int report_end(const models::AdjustmentResult& result, const std::filesystem::path& directory) {
  warn_about_variance_components(result.variance_components);
  print_warnings(result.warnings);
  if (!result.summary.converged()) {
    fmt::print(
        "sigma0 {:.4f}, redundancy {}, {} iterations; the last state was written to {}; the "
        "adjustment did not converge\n",
        result.summary.sigma0, result.summary.redundancy, result.summary.iterations,
        directory.string());
    fmt::print(stderr, "alidade adjust: not solved: {}\n", result.summary.message);
    return kNotSolved;
  }
  fmt::print("sigma0 {:.4f}, redundancy {}, {} iterations; written to {}{}\n",
             result.summary.sigma0, result.summary.redundancy, result.summary.iterations,
             directory.string(),
             result.warnings.empty()
                 ? ""
                 : fmt::format(" ({} warnings, see report.txt)", result.warnings.size()));
  return kSuccess;
}

int run_adjust(const AdjustArguments& arguments) {
  const int threads = thread_count("adjust", arguments.threads);
  const std::filesystem::path directory =
      arguments.out.empty() ? std::filesystem::path(arguments.project).replace_extension(".out")
                            : std::filesystem::path(arguments.out);
  models::AdjustmentResult result;
  ProgressPrinter printer;
  OutputDirectory outputs("adjust", directory);
  const models::RunInformation run = run_information(arguments);
  const auto adjust = [&] {
    result = read_and_adjust(arguments, threads, printer, outputs);
    result.run = run;
    return kSuccess;
  };
  const auto write = [&] {
    std::vector<models::PhaseTime> writing;  // after the outputs: on stderr only
    models::Progress(progress_of(printer), writing).phase("writing the outputs", [&] {
      write_outputs(result, outputs.set(), {arguments.ray_fan}, {arguments.no_detail});
      outputs.commit();
    });
    return kSuccess;
  };
  if (const int status = run_guarded("adjust", adjust); status != kSuccess) return status;
  if (const int status = run_guarded("adjust", write); status != kSuccess) return status;
  return report_end(result, directory);
}

}  // namespace

void add_adjust_command(CLI::App& app, Action& action) {
  auto arguments = std::make_shared<AdjustArguments>();
  CLI::App* command = app.add_subcommand(
      "adjust",
      "adjust a project; writes result.json, residuals.csv, eo.csv, points.csv, report.txt and "
      "SVG plots");
  command->add_option("project", arguments->project, "PROJECT.adj")->required();
  command->add_option("--out", arguments->out, "output directory (default: PROJECT.out)");
  command
      ->add_option("--threads", arguments->threads,
                   "threads of the adjustment (0: all processors; at most the processors)")
      ->check(CLI::NonNegativeNumber);
  add_factorization_option(*command, arguments->factorization);
  command->add_flag("--ray-fan", arguments->ray_fan,
                    "draw the ray fan (photo centre to point) in block_layout.svg");
  add_calibration_options(*command, arguments->calibration,
                          "the carried parameters weighted by it, one correlated prior");
  command->add_option("--no-detail", arguments->no_detail,
                      "leave the observation entries of GROUP (image.CAMERA, gps, imu, control, "
                      "calibration; "
                      "image: every camera) out of result.json; repeatable (residuals.csv keeps "
                      "every observation)");
  command->callback(
      [&action, arguments] { action = [arguments] { return run_adjust(*arguments); }; });
}

}  // namespace alidade::cli
