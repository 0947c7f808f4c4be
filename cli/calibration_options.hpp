// The command-line carry-over of a calibration, shared by `adjust` and
// `georeference`: `--calibration RESULT.json [--use GROUPS] [--weighted]`,
// which replaces the project's `calibration` record (docs/command-line.md;
// the record and its rules: docs/project-format.md, "Carrying a calibration").
#pragma once

#include "alidade/models/block.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace alidade::cli {

struct CalibrationArguments {
  std::string file;  // a result.json, or empty: the project's own record, if any
  std::string use = "camera,mount,sync";
  bool weighted = false;
};

// `weighted_effect` completes --weighted's help: what the covariance does
// in this command.
void add_calibration_options(CLI::App& command, CalibrationArguments& arguments,
                             const std::string& weighted_effect);

// The calibration of `arguments` carried into `block` (read from `project`)
// when --calibration is given; errors as the record's, naming the option.
void carry_command_line_calibration(const CalibrationArguments& arguments,
                                    const std::string& project, models::Block& block);

// " --calibration FILE --use GROUPS [--weighted]" for the run's command
// line, empty without --calibration.
std::string calibration_command_line(const CalibrationArguments& arguments);

}  // namespace alidade::cli
