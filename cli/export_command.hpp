// The `export` sub-command: an adjusted block in another format.
//
//   alidade export colmap RESULT.json --out DIR [--project FILE]
//       [--pixel-size SIZE] [--image-size W,H] [--image-extension EXT]
//
// reads result.json and the project it names and writes the adjusted
// orientations and points as a COLMAP text model (docs/colmap.md). Exit
// status (cli/command.hpp): 0 written; 1 bad input (nothing written);
// 2 an output file could not be written.
#pragma once

#include "alidade/cli/command.hpp"

namespace alidade::cli {

void add_export_command(CLI::App& app, Action& action);

}  // namespace alidade::cli
