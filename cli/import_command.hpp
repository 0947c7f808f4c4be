// The `import` sub-command: other formats as an alidade project.
//
//   alidade import colmap SPARSE_DIR --out FILE.adj [--pixel-size SIZE]
//                                    [--datum free|external]
//
// reads a COLMAP sparse model (text or binary) and writes a project that
// `alidade adjust` runs as it stands (docs/colmap.md). Exit status
// (cli/command.hpp): 0 written; 1 bad input (the file and the record on
// stderr, nothing written).
#pragma once

#include "alidade/cli/command.hpp"

namespace alidade::cli {

void add_import_command(CLI::App& app, Action& action);

}  // namespace alidade::cli
