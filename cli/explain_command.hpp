// `alidade explain RESULT.json OBSERVATION | PARAMETER`: one observation or
// one parameter of a finished adjustment, for teaching and for checking.
//
// OBSERVATION is named as in result.json: `image PHOTO POINT`, `gps PHOTO`,
// `imu PHOTO`, `control POINT`. The project the result names is read again
// and its problem rebuilt at the adjusted values (models/pipeline/adjusted_state.hpp);
// the command prints the observation equation with this observation's
// numbers: observed and computed values, residual, sigma, weight, redundancy
// number, w-test and MDB (result.json's), its design-matrix row from the
// model's analytic Jacobian with the parameter names and values, and the
// effect of a bias of one MDB on the auxiliary parameters.
// PARAMETER (`camera.cam.c`, `photo.f1s1_01.omega`): its estimate and sigma,
// the observations that contribute most to its normal-equation diagonal,
// and its strongest correlations. Exit 0, or 1 for bad input (an unreadable
// result, an unknown observation or parameter).
#pragma once

#include "alidade/cli/command.hpp"

namespace alidade::cli {

void add_explain_command(CLI::App& app, Action& action);

}  // namespace alidade::cli
