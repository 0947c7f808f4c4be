// `alidade adjust PROJECT.adj [--out DIR] [--threads N] [--factorization tree|cholmod]`
// (docs/command-line.md; --factorization: cli/shared_options.hpp):
// parses the project, adjusts it (models/pipeline/adjust_block.hpp) with one line per
// iteration on stderr (iteration, sigma0, largest correction / sigma,
// damping, seconds), and writes DIR/result.json, DIR/residuals.csv,
// DIR/report.txt (io/report/report_text.hpp) and the SVG plots (io/report/svg_plots.hpp)
// atomically; DIR defaults to PROJECT.out (the project file with its
// extension replaced by .out) and is created only after the project parsed
// and could be built.
// Exit status (cli/command.hpp): 0 converged and written; 1 bad input
// (`file:line: ...` on stderr, nothing written); 2 not solved or not
// converged (the outputs are still written and say why).
#pragma once

#include "alidade/cli/command.hpp"

namespace alidade::cli {

void add_adjust_command(CLI::App& app, Action& action);

}  // namespace alidade::cli
