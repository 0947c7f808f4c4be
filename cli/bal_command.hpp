// `alidade bal PROBLEM.txt[.bz2] [--threads N] [--iterations N] [--correction-tolerance T]
//              [--factorization tree|cholmod] [--covariance]`:
// adjusts a Bundle Adjustment in the Large problem (io/formats/bal_file.hpp) with the
// engine's default solver options (lsq/solver.hpp) except those given
// (--factorization: cli/shared_options.hpp), and
// prints one line per iteration on stderr
//     K  cost C  max |dx|/sigma R  lambda L  T s  at E s  [(rejected)]
// (C the cost after an accepted step or of the rejected trial, T the
// iteration's wall time, E the wall time since the adjustment started), then on stdout
//     initial cost: X
//     final cost: Y
//     iterations: K
//     time: S s
// with cost = v^T P v / 2 (half the sum of squared pixel residuals, as Ceres
// reports it) and S the wall time of the adjustment (reading excluded); with
// --covariance, after convergence, also `covariance time: S s` for the
// cofactors of all parameters (lsq/covariance.hpp).
// Exit status per cli/command.hpp: 1 for a malformed file, 2 when the
// adjustment does not converge or is not solvable.
#pragma once

#include "alidade/cli/command.hpp"

namespace alidade::cli {

void add_bal_command(CLI::App& app, Action& action);

}  // namespace alidade::cli
