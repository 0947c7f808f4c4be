// The `georeference` sub-command (see georeference_command.hpp).
#include "alidade/cli/georeference_command.hpp"
#include "alidade/cli/calibration_options.hpp"
#include "alidade/cli/output_directory.hpp"
#include "alidade/cli/run_guarded.hpp"

#include "alidade/io/project/project_parser.hpp"
#include "alidade/io/report/estimates_csv.hpp"
#include "alidade/io/report/georeference_report.hpp"
#include "alidade/io/report/result_json.hpp"
#include "alidade/io/report/svg_plots.hpp"
#include "alidade/models/pipeline/checkpoint_statistics.hpp"
#include "alidade/models/pipeline/georeference_block.hpp"

#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <string>

namespace alidade::cli {
namespace {

struct GeoreferenceArguments {
  std::string project;
  std::string out;
  CalibrationArguments calibration;
};

// The output set of a direct georeferencing (docs/command-line.md, "Output files").
void write_outputs(const models::AdjustmentResult& result, io::OutputSet& set) {
  set.write("result.json", [&](std::ostream& out) { io::write_result_json(result, out); });
  set.write("eo.csv", [&](std::ostream& out) { io::write_eo_csv(result, out); });
  set.write("points.csv", [&](std::ostream& out) { io::write_points_csv(result, out); });
  set.write("report.txt", [&](std::ostream& out) { io::write_georeference_report(result, out); });
  set.write_into([&](const std::filesystem::path& into) { io::write_plots(result, into); });
}

models::Block read_block(const GeoreferenceArguments& arguments) {
  models::Block block = io::parse_project(arguments.project);
  carry_command_line_calibration(arguments.calibration, arguments.project, block);
  return block;
}

void print_summary(const models::AdjustmentResult& result, const std::filesystem::path& directory) {
  const models::CheckpointStatistics& s = result.checkpoint_statistics;
  fmt::print(
      "check-point RMS X Y H {:.3f} {:.3f} {:.3f} m, predicted {:.3f} {:.3f} {:.3f} m; "
      "written to {}\n",
      s.difference[0].rms, s.difference[1].rms, s.difference[2].rms, s.predicted_sigma[0].rms,
      s.predicted_sigma[1].rms, s.predicted_sigma[2].rms, directory.string());
}

int run_georeference(const GeoreferenceArguments& arguments) {
  const std::filesystem::path directory =
      arguments.out.empty()
          ? std::filesystem::path(arguments.project).replace_extension(".georeference")
          : std::filesystem::path(arguments.out);
  OutputDirectory outputs("georeference", directory);
  const models::Block block = read_block(arguments);
  outputs.prepare();  // an unwritable directory is found before the work
  const models::AdjustmentResult result = models::georeference_block(block, arguments.project);
  write_outputs(result, outputs.set());
  outputs.commit();
  print_summary(result, directory);
  return kSuccess;
}

}  // namespace

void add_georeference_command(CLI::App& app, Action& action) {
  auto arguments = std::make_shared<GeoreferenceArguments>();
  CLI::App* command = app.add_subcommand(
      "georeference",
      "direct georeferencing: orient photos from GPS/IMU only, intersect, compare with check "
      "points; writes result.json, eo.csv, points.csv, report.txt and SVG plots");
  command->add_option("project", arguments->project, "PROJECT.adj")->required();
  command->add_option("--out", arguments->out, "output directory (default: PROJECT.georeference)");
  add_calibration_options(*command, arguments->calibration, "propagated into the precision");
  command->callback([&action, arguments] {
    action = [arguments] {
      return run_guarded("georeference", [&] { return run_georeference(*arguments); });
    };
  });
}

}  // namespace alidade::cli
