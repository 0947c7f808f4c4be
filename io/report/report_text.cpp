#include "alidade/io/report/report_text.hpp"

#include "alidade/io/report/report_sections.hpp"

namespace alidade::io {

void write_report(const models::AdjustmentResult& result, std::ostream& out) {
  using namespace report;
  write_failure_banner(result, out);
  write_run_information(result, out);
  write_warnings(result, out);
  write_summary(result, out);
  write_input_notes(result, out);
  write_a_priori_sigmas(result, out);
  write_iterations(result, out);
  write_global_test(result, out);
  write_variance_components(result, out);
  write_residual_rms(result, out);
  write_last_state(result, out);
  write_precision_summary(result, out);
  write_auxiliary_parameters(result, out);
  write_camera_calibration(result, out);
  write_hypothesis_tests(result, out);
  write_point_residuals(result, out);
  write_checkpoints(result, out);
  write_photo_residuals(result, out);
  write_correlations(result, out);
  write_robust(result, out);
  write_rejections(result, out);
  write_largest_residuals(result, out);
  write_timing(result, out);
  write_convergence(result, out);
}

}  // namespace alidade::io
