// `--factorization tree|cholmod` of the solving sub-commands: the numeric
// sparse Cholesky factorisation of lsq::SolverOptions::factorization
// (lsq/solver.hpp). `tree` (the default) is alidade's tree-parallel
// supernodal factorisation, `cholmod` CHOLMOD's own, both on the same
// symbolic analysis: the estimates agree to rounding. CLI11 rejects any
// other value, and --help lists both.
#pragma once

#include "alidade/lsq/solver.hpp"

#include <CLI/CLI.hpp>

namespace alidade::cli {

void add_factorization_option(CLI::App& command, lsq::Factorization& factorization);

}  // namespace alidade::cli
