// The command-line carry-over of a calibration (see calibration_options.hpp).
#include "alidade/cli/calibration_options.hpp"

#include "alidade/io/project/calibration_carry_over.hpp"

namespace alidade::cli {

void add_calibration_options(CLI::App& command, CalibrationArguments& arguments,
                             const std::string& weighted_effect) {
  command.add_option("--calibration", arguments.file,
                     "result.json of a calibration whose auxiliary parameters are used "
                     "(replaces the project's calibration record)");
  command.add_option("--use", arguments.use,
                     "groups taken from --calibration: camera,mount,sync (default: all)");
  command.add_flag("--weighted", arguments.weighted,
                   "keep the calibration's covariance: " + weighted_effect);
}

void carry_command_line_calibration(const CalibrationArguments& arguments,
                                    const std::string& project, models::Block& block) {
  if (arguments.file.empty()) return;
  io::CalibrationRequest request;
  request.file = arguments.file;
  request.weighted = arguments.weighted;
  request.where = {"--calibration " + arguments.file, 0};
  io::set_calibration_groups(arguments.use, request);
  io::carry_calibration(request, project, block);
}

std::string calibration_command_line(const CalibrationArguments& arguments) {
  if (arguments.file.empty()) return "";
  return " --calibration " + arguments.file + " --use " + arguments.use +
         (arguments.weighted ? " --weighted" : "");
}

}  // namespace alidade::cli
