// Report sections about the adjustment as a whole: failure banner, summary,
// iterations, global test, variance components, residual RMS, convergence.
#include "alidade/io/report/display_units.hpp"
#include "alidade/io/report/report_sections.hpp"

#include "alidade/models/observations/observation_kind.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>

namespace alidade::io::report {

namespace {

const char* frame_name(const models::Frame& frame) {
  switch (frame.kind) {
    case models::FrameKind::geocentric:
      return "geocentric (ECEF X Y Z)";
    case models::FrameKind::utm:
      return "utm (E N h)";
    case models::FrameKind::local:
      return "local (E N U)";
  }
  return "?";
}

}  // namespace

void heading(std::ostream& out, const std::string& title) {
  out << '\n' << title << '\n' << std::string(title.size(), '=') << '\n';
}

void write_line(std::ostream& out, const std::string& text) {
  out << text.substr(0, text.find_last_not_of(' ') + 1) << '\n';
}

std::string in_unit(const models::NaturalUnit& unit, double si, int decimals) {
  using Q = models::Quantity;
  const bool per_image = unit == Q::per_image_1 || unit == Q::per_image_2 ||
                         unit == Q::per_image_4 || unit == Q::per_image_6;
  if (per_image) return fmt::format("{:.3g}", to_display(unit, si));
  return fmt::format("{:.{}f}", to_display(unit, si), decimals);
}

int unit_decimals(const models::NaturalUnit& unit) {
  if (unit == models::Quantity::image_length) return 4;
  return unit == models::Quantity::length ? 3 : 2;
}

// The termination in words: "no convergence", "rank deficient", ...
std::string termination_words(lsq::Termination termination) {
  std::string words = lsq::termination_name(termination);
  std::replace(words.begin(), words.end(), '_', ' ');
  return words;
}

void write_failure_banner(const models::AdjustmentResult& r, std::ostream& out) {
  if (r.summary.converged()) return;
  const std::string rule(78, '*');
  out << rule << '\n'
      << fmt::format("*** ADJUSTMENT FAILED: {}\n", termination_words(r.summary.termination))
      << fmt::format("*** {}\n", r.summary.message.empty() ? "(no message)" : r.summary.message);
  if (!r.summary.undetermined_parameters.empty()) {
    out << "*** undetermined parameters:";
    for (const auto& name : r.summary.undetermined_parameters) out << ' ' << name;
    out << '\n';
  }
  out << "*** The values and statistics below are those of the last state, not estimates.\n"
      << rule << '\n';
}

void write_summary(const models::AdjustmentResult& r, std::ostream& out) {
  heading(out, "Project summary");
  out << fmt::format("{:<28}{}\n", "title", r.title)
      << fmt::format("{:<28}{}\n", "project", r.project);
  std::string frame = frame_name(r.frame);
  if (r.frame.kind == models::FrameKind::utm)
    frame += fmt::format(", zone {}{}", r.frame.utm_zone, r.frame.northern ? "N" : "S");
  out << fmt::format("{:<28}{}\n", "frame", frame);
  if (!r.datum.empty()) out << fmt::format("{:<28}{}: {}\n", "datum", r.datum, r.datum_detail);
  const auto row = [&](const char* label, std::int64_t n) {
    out << fmt::format("{:<28}{:>12}\n", label, n);
  };
  row("photos", r.photos);
  row("points", r.points);
  row("control points", r.control_points);
  row("check points", r.check_points);
  row("image observations", r.image_observations);
  row("check-point rays (not adj.)", r.check_point_rays);
  row("GPS observations", r.gps_observations);
  row("IMU observations", r.imu_observations);
  row("observation components", r.summary.observations);
  row("unknowns", r.summary.unknowns);
  row("redundancy", r.summary.redundancy);
}

void write_iterations(const models::AdjustmentResult& r, std::ostream& out) {
  heading(out, "Iterations");
  out << fmt::format("{:>4} {:>16} {:>10} {:>14} {:>10} {:>9}  {}\n", "it", "v^T P v", "sigma0",
                     "corr./sigma", "lambda", "seconds", "step");
  std::size_t round = 0;
  for (std::size_t i = 0; i < r.summary.log.size(); ++i) {
    for (; round < r.rounds.size() && r.rounds[round].first_log_entry == static_cast<int>(i);
         ++round)
      out << "-- " << r.rounds[round].label << '\n';
    const auto& it = r.summary.log[i];
    out << fmt::format("{:>4} {:>16.6g} {:>10.4f} {:>14.3e} {:>10.2e} {:>9.3f}  {}\n", it.iteration,
                       it.vtpv, it.sigma0, it.max_correction_ratio, it.lambda, it.seconds,
                       std::string(it.accepted ? "accepted" : "rejected") +
                           (it.reused_factorization ? ", factor reused" : ""));
  }
  out << fmt::format(
      "initial v^T P v {:.6g}, final {:.6g}, {} iterations in {} solve{}, {:.3f} s\n",
      r.summary.initial_vtpv, r.summary.final_vtpv, r.summary.iterations, r.rounds.size(),
      r.rounds.size() == 1 ? "" : "s", r.summary.seconds);
  const models::IterationTimes& times = r.iteration_times;
  out << fmt::format(
      "time in assembly {:.3f} s, factorisation {:.3f} s, solve and back-substitution {:.3f} s, "
      "evaluation {:.3f} s\n",
      times.assembly, times.factorization, times.step, times.evaluation);
  if (!r.summary.ordering.empty()) out << "ordering: " << r.summary.ordering << "\n";
}

void write_global_test(const models::AdjustmentResult& r, std::ostream& out) {
  heading(out, "Sigma0 and global test");
  const auto& g = r.global_test;
  out << fmt::format("{:<28}{:.4f}\n", "sigma0 a posteriori", r.summary.sigma0)
      << fmt::format("{:<28}{:.4f}\n", "sigma0^2 (test statistic)", g.statistic)
      << fmt::format("{:<28}[{:.4f}, {:.4f}]\n", "accepted bounds", g.lower, g.upper)
      << fmt::format("{:<28}{:.0f}\n", "degrees of freedom", g.degrees_of_freedom)
      << fmt::format("{:<28}{}\n", "result", g.passed ? "passed" : "FAILED");
  out << fmt::format(
      "Tested: H0 sigma0 = 1 (the a priori weights fit the residuals), v^T P v / r ~ chi^2(r) / "
      "r;\n"
      "  accepted when {:.4f} <= sigma0^2 <= {:.4f}, two-sided, alpha = {}.\n",
      g.lower, g.upper, r.settings.alpha);
  if (!r.summary.converged())
    out << "Not conclusive: the adjustment did not converge (see the top of this report).\n";
}

namespace {

// vce=on: whether the factors settled and which groups kept their a priori factor.
void write_variance_component_status(const models::VarianceComponentResult& vce,
                                     std::ostream& out) {
  if (!vce.estimated) return;
  if (vce.settled)
    out << fmt::format("Variance factors estimated: settled after {} re-solve{}.\n", vce.rounds,
                       vce.rounds == 1 ? "" : "s");
  else
    out << fmt::format(
        "Variance factors estimated: NOT settled after {} re-solves (a factor still changed by "
        "{:.1f} %); the factors in use are not the estimates.\n",
        vce.rounds, 100 * vce.largest_change);
  for (const auto& group : vce.kept)
    out << fmt::format(
        "{}: redundancy below {:.0f}, too small for its factor to mean anything (relative sigma "
        "sqrt(2 / r) above {:.2f}): a priori factor kept.\n",
        group, vce.minimum_redundancy, std::sqrt(2 / vce.minimum_redundancy));
}

}  // namespace

void write_variance_components(const models::AdjustmentResult& r, std::ostream& out) {
  if (r.groups.empty()) return;
  heading(out, "Variance components");
  out << fmt::format("{:<20} {:>10} {:>12} {:>8} {:>12} {:>12}\n", "group", "count", "redundancy",
                     "share", "factor", "estimated");
  for (const auto& g : r.groups) {
    const double share = g.count > 0 ? g.redundancy / static_cast<double>(g.count) : 0.0;
    out << fmt::format("{:<20} {:>10} {:>12.2f} {:>8.3f} {:>12.4f} {:>12.4f}\n", g.name, g.count,
                       g.redundancy, share, g.variance_factor, g.estimated_factor);
  }
  out << "share = redundancy / count; factor: variance factor in use; estimated: Foerstner "
         "estimate.\n";
  write_variance_component_status(r.variance_components, out);
}

void write_residual_rms(const models::AdjustmentResult& r, std::ostream& out) {
  if (r.groups.empty()) return;
  heading(out, "RMS of residuals");
  for (const auto& g : r.groups) {
    const models::ObservationKindInfo& kind = models::describe_group(g.name);
    std::string line = fmt::format("{:<20}", g.name);
    for (std::size_t c = 0; c < g.rms.size(); ++c) {
      const std::string name = kind.component_name(r.block, static_cast<int>(c));
      const models::NaturalUnit unit = kind.unit_of(r.block, static_cast<int>(c));
      if (std::isnan(g.rms[c]) && kind.block_component_name) continue;  // a carried one held fixed
      if (std::isnan(g.rms[c]))  // no observation of the group has this component
        line += fmt::format(" {:>8} {:>9} {:<6}", name, "-", "");
      else
        line += fmt::format(" {:>8} {:>9} {:<6}", name,
                            in_unit(unit, g.rms[c], unit_decimals(unit)), display_unit(unit).name);
    }
    write_line(out, line);
  }
}

void write_convergence(const models::AdjustmentResult& r, std::ostream& out) {
  heading(out, "Convergence");
  const std::string words = termination_words(r.summary.termination);
  const std::string& message = r.summary.message;
  out << (message.empty() || message == words ? words : words + ": " + message) << '\n';
}

}  // namespace alidade::io::report
