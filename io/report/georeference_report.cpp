// report.txt of `alidade georeference` (see georeference_report.hpp).
#include "alidade/io/report/georeference_report.hpp"

#include "alidade/io/report/display_units.hpp"

#include "alidade/io/report/report_sections.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>

namespace alidade::io {
namespace {

void write_overview(const models::AdjustmentResult& r, std::ostream& out) {
  report::heading(out, "Direct georeferencing: " + r.title);
  out << fmt::format("project            {}\n", r.project);
  out << fmt::format("photos oriented    {} of {} from GPS/IMU, without adjustment\n",
                     r.orientation_precision.photos, r.photos);
  const auto& calibration = r.block.calibration;
  if (!calibration)
    out << "auxiliary values   as given in the project (lever arm, boresight, sync, camera)\n";
  else
    out << fmt::format("auxiliary values   {} parameters carried from {}{}\n",
                       calibration->names.size(), calibration->file,
                       calibration->weighted ? ", weighted with its covariance" : "");
  out << "sigmas             a priori (sigma0 = 1), propagated from the GPS, IMU and image\n"
         "                   sigmas"
      << (calibration && calibration->weighted ? " and the calibration's covariance\n" : "\n");
}

std::string metres(double value) {
  return std::isfinite(value) ? fmt::format("{:>9.3f}", value) : fmt::format("{:>9}", "-");
}

void write_table_1(const models::AdjustmentResult& r, std::ostream& out) {
  if (r.checkpoints.empty()) return;
  report::heading(out, "Check points: given - intersected, and predicted sigma (m)");
  report::write_line(out, fmt::format("{:<16} {:>5} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}", "point",
                                      "rays", "dX", "dY", "dH", "sX", "sY", "sH"));
  for (const auto& c : r.checkpoints) {
    if (!c.failure.empty()) {
      out << fmt::format("{:<16} {:>5} not intersected: {}\n", c.point, c.rays, c.failure);
      continue;
    }
    std::string line = fmt::format("{:<16} {:>5}", c.point, c.rays);
    for (int a = 0; a < 3; ++a) line += fmt::format(" {}", metres(c.difference(a)));
    for (int a = 0; a < 3; ++a) line += fmt::format(" {}", metres(c.predicted_sigma(a)));
    report::write_line(out, line);
  }
  const models::CheckpointStatistics& s = r.checkpoint_statistics;
  std::string observed = fmt::format("{:<22}", "RMS observed");
  std::string predicted = fmt::format("{:<22}", "RMS predicted");
  std::string ratio = fmt::format("{:<22}", "observed / predicted");
  for (int a = 0; a < 3; ++a) {
    observed += fmt::format(" {}", metres(s.difference[a].rms));
    predicted += fmt::format(" {}", metres(s.predicted_sigma[a].rms));
    ratio += fmt::format(" {}", metres(s.observed_over_predicted[a]));
  }
  report::write_line(out, observed);
  report::write_line(out, predicted);
  report::write_line(out, ratio);
  out << fmt::format("over {} / {} / {} check points in X / Y / H; X Y H in frame axes\n",
                     s.difference[0].count, s.difference[1].count, s.difference[2].count);
}

void write_orientation_precision(const models::AdjustmentResult& r, std::ostream& out) {
  const models::OrientationPrecision& precision = r.orientation_precision;
  if (precision.photos == 0) return;
  report::heading(out, "A priori precision of the orientations");
  out << "           sX (m)  sY (m)  sZ (m)  s_omega (\")  s_phi (\")  s_kappa (\")\n";
  const auto row = [&](const char* label, double models::ComponentStatistics::*statistic) {
    std::array<double, 6> v{};
    for (std::size_t c = 0; c < v.size(); ++c) v[c] = precision.sigma[c].*statistic;
    out << fmt::format("{:<8} {:>8.3f} {:>7.3f} {:>7.3f} {:>12.1f} {:>10.1f} {:>12.1f}\n", label,
                       v[0], v[1], v[2], arcsec_from_rad(v[3]), arcsec_from_rad(v[4]),
                       arcsec_from_rad(v[5]));
  };
  row("mean", &models::ComponentStatistics::mean);
  row("largest", &models::ComponentStatistics::largest_abs);
}

}  // namespace

void write_georeference_report(const models::AdjustmentResult& result, std::ostream& out) {
  write_overview(result, out);
  write_table_1(result, out);
  write_orientation_precision(result, out);
  report::write_auxiliary_parameters(result, out);
}

}  // namespace alidade::io
