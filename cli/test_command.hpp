// `alidade test RESULT.json HYPOTHESIS... [--alpha A]`: an F-test of the
// auxiliary parameters of a finished adjustment, read back from its
// result.json. Each HYPOTHESIS is either `NAME=VALUE` (the auxiliary
// parameter NAME equals VALUE, SI units: one row of H x = w) or `NAME`
// alone, a parameter or a group prefix (`mount.m1.boresight`,
// `imu_drift.s1.rate`) whose every component equals zero. All hypotheses
// together form one test, T = (Hx - w)^T (H Qxx H^T)^-1 (Hx - w) / (h s0^2)
// against F(1 - alpha; h, r) (alpha default 0.001). Prints the hypotheses,
// T, the critical value, p and `decision: significant` (H0 rejected) or
// `decision: not significant`. Exit 0 when the test ran, 1 on bad input
// (unreadable result, unknown name, bad value, a component named twice, a
// cofactor not available) with the reason on stderr.
#pragma once

#include "alidade/cli/command.hpp"

namespace alidade::cli {

void add_test_command(CLI::App& app, Action& action);

}  // namespace alidade::cli
