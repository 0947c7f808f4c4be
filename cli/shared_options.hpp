// The command-line options several sub-commands share (docs/command-line.md):
//  - `--threads N` of the solving sub-commands: 0 for all processors, at most
//    the processors the process may use (base/thread_policy.hpp), with a note
//    on stderr when N asked for more;
//  - `--factorization tree|cholmod` of the solving sub-commands: the numeric
//    sparse Cholesky factorisation of lsq::SolverOptions::factorization
//    (lsq/solver.hpp). `tree` (the default) is alidade's tree-parallel
//    supernodal factorisation, `cholmod` CHOLMOD's own, both on the same
//    symbolic analysis: the estimates agree to rounding. CLI11 rejects any
//    other value, and --help lists both;
//  - `--pixel-size SIZE` of `import colmap` and `export colmap`: the side of
//    a (square) pixel, an image length with an optional unit (`4.6um`,
//    `0.0046mm`; a plain number is in mm, the project format's image default).
#pragma once

#include "alidade/lsq/solver.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace alidade::cli {

// The threads `command` runs on for --threads `requested`.
int thread_count(const char* command, int requested);

void add_factorization_option(CLI::App& command, lsq::Factorization& factorization);

inline constexpr const char* kDefaultPixelSize = "1um";

// The pixel size in metres; throws models::InputError naming the option and
// the value when it is not a positive image length.
double pixel_size_m(const std::string& text);

}  // namespace alidade::cli
