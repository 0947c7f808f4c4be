// The sections of report.txt (io/report/report_text.hpp), one function each; each
// writes its heading and its table from the AdjustmentResult alone, and
// nothing when it has nothing to show (except where noted). Residual-type
// quantities are shown in the natural unit of their kind's description
// (models/observations/observation_kind.hpp).
#pragma once

#include "alidade/models/pipeline/adjustment_result.hpp"

#include <ostream>
#include <string>

namespace alidade::io::report {

// "== TITLE ==" heading line followed by an underline.
void heading(std::ostream& out, const std::string& title);

// Writes `text` without trailing blanks, and a newline.
void write_line(std::ostream& out, const std::string& text);

// A residual-type quantity (SI) in `unit`, without the unit's name: with
// `decimals` decimals, or 3 significant digits in the units of the Brown
// coefficients (mm^-n, whose values are far from 1).
std::string in_unit(const models::NaturalUnit& unit, double si, int decimals);

// The decimals of a residual-type quantity in `unit`: 3 in m, 4 in mm (the
// camera's c, x0, y0), 2 otherwise.
int unit_decimals(const models::NaturalUnit& unit);

// report_sections_adjustment.cpp
void write_failure_banner(const models::AdjustmentResult& r,
                          std::ostream& out);  // only when not converged
void write_summary(const models::AdjustmentResult& r, std::ostream& out);
// report_sections_input.cpp
void write_input_notes(const models::AdjustmentResult& r, std::ostream& out);
void write_iterations(const models::AdjustmentResult& r, std::ostream& out);
void write_global_test(const models::AdjustmentResult& r, std::ostream& out);
void write_variance_components(const models::AdjustmentResult& r, std::ostream& out);
void write_residual_rms(const models::AdjustmentResult& r, std::ostream& out);
void write_convergence(const models::AdjustmentResult& r, std::ostream& out);  // always

// report_sections_parameters.cpp
void write_auxiliary_parameters(const models::AdjustmentResult& r, std::ostream& out);
void write_camera_calibration(const models::AdjustmentResult& r, std::ostream& out);
void write_hypothesis_tests(const models::AdjustmentResult& r, std::ostream& out);
void write_correlations(const models::AdjustmentResult& r, std::ostream& out);

// report_sections_observations.cpp
void write_checkpoints(const models::AdjustmentResult& r, std::ostream& out);
void write_rejections(const models::AdjustmentResult& r, std::ostream& out);
void write_largest_residuals(const models::AdjustmentResult& r, std::ostream& out);

// report_sections_warnings.cpp
void write_warnings(const models::AdjustmentResult& r, std::ostream& out);

// report_sections_last_state.cpp
void write_last_state(const models::AdjustmentResult& r,
                      std::ostream& out);  // only when not solved

// report_sections_robust.cpp
void write_robust(const models::AdjustmentResult& r, std::ostream& out);  // only when robust is on

// report_sections_run.cpp
void write_run_information(const models::AdjustmentResult& r, std::ostream& out);  // always
void write_timing(const models::AdjustmentResult& r, std::ostream& out);

// report_sections_sigmas.cpp
void write_a_priori_sigmas(const models::AdjustmentResult& r, std::ostream& out);

// report_sections_precision.cpp
void write_precision_summary(const models::AdjustmentResult& r, std::ostream& out);

// report_sections_points.cpp
void write_point_residuals(const models::AdjustmentResult& r, std::ostream& out);

// report_sections_sensors.cpp
void write_photo_residuals(const models::AdjustmentResult& r, std::ostream& out);

}  // namespace alidade::io::report
