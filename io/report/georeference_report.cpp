// report.txt of `alidade georeference` (see georeference_report.hpp).
#include "alidade/io/report/georeference_report.hpp"

#include "alidade/io/report/display_units.hpp"

#include "alidade/io/report/report_sections.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace alidade::io {
namespace {

void write_overview(const models::AdjustmentResult& r, std::ostream& out) {
  report::heading(out, "Direct georeferencing: " + r.title);
  int oriented = 0;
  for (const auto& parameter : r.parameters)
    oriented += parameter.name.rfind("photo.", 0) == 0 && parameter.name.ends_with(".X");
  out << fmt::format("project            {}\n", r.project);
  out << fmt::format("photos oriented    {} of {} from GPS/IMU, without adjustment\n", oriented,
                     r.photos);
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
    for (int a = 0; a < 3; ++a) line += " " + metres(c.difference(a));
    for (int a = 0; a < 3; ++a) line += " " + metres(c.predicted_sigma(a));
    report::write_line(out, line);
  }
  const CheckpointRms rms = checkpoint_rms(r);
  std::string observed = fmt::format("{:<22}", "RMS observed");
  std::string predicted = fmt::format("{:<22}", "RMS predicted");
  std::string ratio = fmt::format("{:<22}", "observed / predicted");
  for (int a = 0; a < 3; ++a) {
    observed += " " + metres(rms.observed(a));
    predicted += " " + metres(rms.predicted(a));
    ratio += " " + metres(rms.observed(a) / rms.predicted(a));
  }
  report::write_line(out, observed);
  report::write_line(out, predicted);
  report::write_line(out, ratio);
  out << fmt::format("over {} / {} / {} check points in X / Y / H; X Y H in frame axes\n",
                     rms.count[0], rms.count[1], rms.count[2]);
}

void write_orientation_precision(const models::AdjustmentResult& r, std::ostream& out) {
  static const char* const kNames[] = {".X", ".Y", ".Z", ".omega", ".phi", ".kappa"};
  std::array<double, 6> sum{}, largest{};
  int photos = 0;
  for (const auto& p : r.parameters) {
    if (p.name.rfind("photo.", 0) != 0) continue;
    for (int c = 0; c < 6; ++c)
      if (p.name.ends_with(kNames[c])) {
        sum[c] += p.sigma;
        largest[c] = std::max(largest[c], p.sigma);
        photos += c == 0;
      }
  }
  if (photos == 0) return;
  report::heading(out, "A priori precision of the orientations");
  out << "           sX (m)  sY (m)  sZ (m)  s_omega (\")  s_phi (\")  s_kappa (\")\n";
  const auto row = [&](const char* label, const std::array<double, 6>& v, double scale) {
    out << fmt::format("{:<8} {:>8.3f} {:>7.3f} {:>7.3f} {:>12.1f} {:>10.1f} {:>12.1f}\n", label,
                       v[0] * scale, v[1] * scale, v[2] * scale, arcsec_from_rad(v[3] * scale),
                       arcsec_from_rad(v[4] * scale), arcsec_from_rad(v[5] * scale));
  };
  row("mean", sum, 1.0 / photos);
  row("largest", largest, 1.0);
}

}  // namespace

CheckpointRms checkpoint_rms(const models::AdjustmentResult& r) {
  CheckpointRms rms;
  Eigen::Vector3d observed = Eigen::Vector3d::Zero(), predicted = Eigen::Vector3d::Zero();
  for (const auto& c : r.checkpoints) {
    if (!c.failure.empty()) continue;
    for (int a = 0; a < 3; ++a) {
      if (!std::isfinite(c.difference(a)) || !std::isfinite(c.predicted_sigma(a))) continue;
      observed(a) += c.difference(a) * c.difference(a);
      predicted(a) += c.predicted_sigma(a) * c.predicted_sigma(a);
      ++rms.count[a];
    }
  }
  for (int a = 0; a < 3; ++a)
    if (rms.count[a] > 0) {
      rms.observed(a) = std::sqrt(observed(a) / rms.count[a]);
      rms.predicted(a) = std::sqrt(predicted(a) / rms.count[a]);
    }
  return rms;
}

void write_georeference_report(const models::AdjustmentResult& result, std::ostream& out) {
  write_overview(result, out);
  write_table_1(result, out);
  write_orientation_precision(result, out);
  report::write_auxiliary_parameters(result, out);
}

}  // namespace alidade::io
