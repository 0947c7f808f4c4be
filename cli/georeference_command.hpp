// `alidade georeference PROJECT.adj`: direct georeferencing. Orients every
// photo from its GPS and IMU observations and the project's known auxiliary
// parameters only (no adjustment), intersects the ground points and prints
// the differences at control and check points with their RMS in X, Y, H
// (the ICC paper's Table 1). Exit status 0, or 1 for bad input.
#pragma once

#include "alidade/cli/command.hpp"

namespace alidade::cli {

void add_georeference_command(CLI::App& app, Action& action);

}  // namespace alidade::cli
