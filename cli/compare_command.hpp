// `alidade compare A.json B.json GROUP [--alpha A]`: whether the auxiliary
// parameter group GROUP (`mount.m1.boresight`, or one parameter) differs
// between two independent adjustments, read back from their result.json
// (the ICC paper's section 3.3 question: is the boresight stable between
// flights?). With d = x_A - x_B over the components of GROUP (matched by
// name, both results must have the same ones) and
// Sigma_d = s0A^2 Q_A + s0B^2 Q_B, T = d^T Sigma_d^-1 d / h against
// F(1 - alpha; h, r_A + r_B) (alpha default 0.001). Prints each component's
// A and B values, difference and its sigma (angles in arc-seconds,
// angular rates in arc-seconds per second, otherwise SI units), then T, the
// critical value, p and `decision: significant` or `decision: not
// significant`. Exit 0 when the test ran, 1 on bad input.
#pragma once

#include "alidade/cli/command.hpp"

namespace alidade::cli {

void add_compare_command(CLI::App& app, Action& action);

}  // namespace alidade::cli
