// Report sections about parameters: auxiliary parameters (with the seed
// paper's boresight table), camera calibration, hypothesis tests and
// correlations.
#include "alidade/io/report/report_sections.hpp"

#include "alidade/io/report/angle_format.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string_view>
#include <vector>

namespace alidade::io::report {

namespace {

enum class Unit { angle, angle_rate, length, velocity, time, scale, other };

Unit unit_of(std::string_view name) {
  const auto has = [&](std::string_view part) { return name.find(part) != std::string_view::npos; };
  if (has(".boresight.") || has(".offset.") || has("datum.rotation.")) return Unit::angle;
  if (has(".rate.")) return Unit::angle_rate;
  if (has(".lever.") || has(".shift.")) return Unit::length;
  if (has(".velocity.")) return Unit::velocity;
  if (name.ends_with(".sync")) return Unit::time;
  if (name == "datum.scale") return Unit::scale;
  return Unit::other;
}

struct Formatted {
  std::string given, value, difference, sigma;
};

// A quantity of the parameter's unit; `fine` with the precision of a
// sigma or a difference (angles in arc-seconds rather than D M S).
std::string format_quantity(Unit unit, double x, bool fine) {
  switch (unit) {
    case Unit::angle:
      return fine ? format_arcsec(x, 2) : format_dms(x, 2);
    case Unit::angle_rate:
      return format_arcsec(x, 4) + "/s";
    case Unit::length:
      return fmt::format("{:.4f} m", x);
    case Unit::velocity:
      return fmt::format("{:.6f} m/s", x);
    case Unit::time:
      return fmt::format("{:.6f} s", x);
    case Unit::scale:
      return fmt::format("{:.3f} ppm", x * 1e6);
    case Unit::other:
      break;
  }
  return fmt::format(fmt::runtime(fine ? "{:.3g}" : "{:.6g}"), x);
}

Formatted format_auxiliary(const models::ParameterResult& p) {
  const Unit unit = unit_of(p.name);
  const bool fixed = p.state == "fixed";
  return {format_quantity(unit, p.given, false), format_quantity(unit, p.value, false),
          fixed ? "-" : format_quantity(unit, p.difference, true),
          fixed ? "-" : fmt::format("({})", format_quantity(unit, p.sigma, true))};
}

std::string t_text(const models::ParameterResult& p) {
  return p.state == "fixed" || p.sigma <= 0 ? "-" : fmt::format("{:.2f}", p.t_value);
}

bool is_camera(const models::ParameterResult& p) {
  return std::string_view(p.name).starts_with("camera.");
}

// The ICC paper's Table 2: one row per mount, omega phi kappa with sigmas.
void write_boresight_table(const models::AdjustmentResult& r, std::ostream& out) {
  std::map<std::string, std::array<const models::ParameterResult*, 3>> mounts;
  static constexpr std::array<std::string_view, 3> kAngles{"omega", "phi", "kappa"};
  for (const auto& p : r.parameters) {
    const std::string_view name = p.name;
    const auto at = name.find(".boresight.");
    if (!name.starts_with("mount.") || at == std::string_view::npos) continue;
    const auto angle = std::find(kAngles.begin(), kAngles.end(), name.substr(at + 11));
    if (angle == kAngles.end()) continue;
    mounts[std::string(name.substr(6, at - 6))][angle - kAngles.begin()] = &p;
  }
  if (mounts.empty()) return;
  out << "\nBoresight misalignment (camera to IMU) and standard deviations\n";
  out << fmt::format("{:<12} {:>16} {:>9}  {:>16} {:>9}  {:>16} {:>9}\n", "mount", "omega",
                     "(s.omega)", "phi", "(s.phi)", "kappa", "(s.kappa)");
  for (const auto& [mount, angles] : mounts) {
    std::string line = fmt::format("{:<12}", mount);
    for (const auto* p : angles) {
      if (p == nullptr) {
        line += fmt::format(" {:>16} {:>9} ", "-", "");
        continue;
      }
      const auto f = format_auxiliary(*p);
      line += fmt::format(" {:>16} {:>9} ", f.value, f.sigma);
    }
    write_line(out, line);
  }
}

Formatted format_calibration(const models::ParameterResult& p) {
  const std::string_view name = p.name;
  const auto component = name.substr(name.rfind('.') + 1);
  const bool fixed = p.state == "fixed";
  const auto both = [&](double scale, const char* spec, const char* unit) {
    const auto text = [&](double x) { return fmt::format(fmt::runtime(spec), x * scale) + unit; };
    return Formatted{text(p.given), text(p.value), fixed ? "-" : text(p.difference),
                     fixed ? "-" : text(p.sigma)};
  };
  if (component == "c" || component == "x0" || component == "y0") return both(1e3, "{:.4f}", " mm");
  if (component == "k1") return both(1e-6, "{:.4e}", " mm^-2");
  if (component == "k2") return both(1e-12, "{:.4e}", " mm^-4");
  if (component == "k3") return both(1e-18, "{:.4e}", " mm^-6");
  if (component == "p1" || component == "p2") return both(1e-3, "{:.4e}", " mm^-1");
  return both(1e6, "{:.2f}", " um");  // Ebner b1..b12
}

// Fixed auxiliary parameters folded per family (the name's first part:
// imu_drift, gps_drift, mount, datum) and given value when there are at
// least kFoldAtLeast of them: "48 imu_drift parameters fixed at 0.00"".
constexpr std::size_t kFoldAtLeast = 3;

struct FixedFamily {
  std::string family, value;
  std::vector<std::string> patterns;  // names with the scope (second part) as '*'
  std::size_t count = 0;
};

std::string pattern_of(const std::string& name) {
  const auto first = name.find('.');
  const auto second = first == std::string::npos ? first : name.find('.', first + 1);
  if (second == std::string::npos) return name;
  return name.substr(0, first + 1) + "*" + name.substr(second);
}

std::vector<FixedFamily> fixed_families(const models::AdjustmentResult& r) {
  std::vector<FixedFamily> families;
  for (const auto& p : r.parameters) {
    if (!p.auxiliary || is_camera(p) || p.state != "fixed") continue;
    const std::string family = p.name.substr(0, p.name.find('.'));
    const std::string value = format_auxiliary(p).value;
    auto it = std::find_if(families.begin(), families.end(),
                           [&](const auto& f) { return f.family == family && f.value == value; });
    if (it == families.end())
      it = families.insert(families.end(), FixedFamily{family, value, {}, 0});
    const std::string pattern = pattern_of(p.name);
    if (std::find(it->patterns.begin(), it->patterns.end(), pattern) == it->patterns.end())
      it->patterns.push_back(pattern);
    ++it->count;
  }
  return families;
}

bool folded(const std::vector<FixedFamily>& families, const models::ParameterResult& p) {
  if (p.state != "fixed") return false;
  const std::string family = p.name.substr(0, p.name.find('.'));
  const std::string value = format_auxiliary(p).value;
  return std::any_of(families.begin(), families.end(), [&](const auto& f) {
    return f.family == family && f.value == value && f.count >= kFoldAtLeast;
  });
}

void write_fixed_families(const std::vector<FixedFamily>& families, std::ostream& out) {
  for (const auto& f : families) {
    if (f.count < kFoldAtLeast) continue;
    std::string names;
    for (const auto& pattern : f.patterns) names += (names.empty() ? "" : ", ") + pattern;
    out << fmt::format("{} {} parameters fixed at {}: {}\n", f.count, f.family, f.value, names);
  }
}

}  // namespace

void write_auxiliary_parameters(const models::AdjustmentResult& r, std::ostream& out) {
  const bool any = std::any_of(r.parameters.begin(), r.parameters.end(),
                               [](const auto& p) { return p.auxiliary && !is_camera(p); });
  if (!any) return;
  heading(out, "Auxiliary parameters");
  constexpr const char* kRow = "{:<40} {:>18} {:>18} {:>16} {:>16} {:>9}  {}\n";
  out << fmt::format(fmt::runtime(kRow), "parameter", "given", "value", "difference", "(sigma)",
                     "t", "state");
  const std::vector<FixedFamily> families = fixed_families(r);
  for (const auto& p : r.parameters) {
    if (!p.auxiliary || is_camera(p) || folded(families, p)) continue;
    const auto f = format_auxiliary(p);
    out << fmt::format(fmt::runtime(kRow), p.name, f.given, f.value, f.difference, f.sigma,
                       t_text(p), p.state);
  }
  write_fixed_families(families, out);
  out << "Angles in D M S with differences and sigmas in arc-seconds, drift rates per second;\n"
         "difference = value - given; t = difference / sigma (H0: the given value holds).\n";
  write_boresight_table(r, out);
}

void write_camera_calibration(const models::AdjustmentResult& r, std::ostream& out) {
  if (std::none_of(r.parameters.begin(), r.parameters.end(), is_camera)) return;
  heading(out, "Camera calibration");
  constexpr const char* kRow = "{:<32} {:>20} {:>20} {:>20} {:>20} {:>9}  {}\n";
  out << fmt::format(fmt::runtime(kRow), "parameter", "given", "value", "difference", "sigma", "t",
                     "state");
  for (const auto& p : r.parameters) {
    if (!is_camera(p)) continue;
    const auto f = format_calibration(p);
    out << fmt::format(fmt::runtime(kRow), p.name, f.given, f.value, f.difference, f.sigma,
                       t_text(p), p.state);
  }
  out << "difference = value - given; t = difference / sigma (H0: the given value holds).\n";
}

void write_hypothesis_tests(const models::AdjustmentResult& r, std::ostream& out) {
  if (r.tests.empty()) return;
  heading(out, "Hypothesis tests");
  for (const auto& t : r.tests) {
    const auto& h = t.test;
    std::string names;
    for (const auto& name : t.parameters) names += (names.empty() ? "" : ", ") + name;
    out << fmt::format("{}\n  parameters: {}\n", t.hypothesis, names.empty() ? "-" : names);
    if (h.rows == 1) {
      out << fmt::format(
          "  t = {:.3f}, critical t = {:.3f}, p = {:.4g}: {}\n"
          "  Tested: H0 the parameter is zero; |t| = |x| / sigma_x ~ t(r = {:.0f}), two-sided,\n"
          "  alpha = {}; H0 rejected (parameter significant) when |t| > {:.3f}.\n",
          std::sqrt(h.statistic), std::sqrt(h.critical), h.p_value,
          h.rejected ? "significant" : "not significant", h.redundancy, r.settings.alpha,
          std::sqrt(h.critical));
    } else {
      out << fmt::format(
          "  F = {:.3f}, critical F = {:.3f}, p = {:.4g}: {}\n"
          "  Tested: H0 H x = w; T = (Hx - w)^T (H Qxx H^T)^-1 (Hx - w) / (h sigma0^2) ~ F(h = {}, "
          "r = {:.0f}),\n  alpha = {}; H0 rejected (parameters significant) when T > {:.3f}.\n",
          h.statistic, h.critical, h.p_value, h.rejected ? "significant" : "not significant",
          h.rows, h.redundancy, r.settings.alpha, h.critical);
    }
  }
}

void write_correlations(const models::AdjustmentResult& r, std::ostream& out) {
  std::vector<const models::CorrelationResult*> high;
  for (const auto& c : r.correlations)
    if (std::fabs(c.rho) >= 0.9) high.push_back(&c);
  heading(out, "Correlations |rho| >= 0.9 among auxiliary parameters");
  if (high.empty()) {
    out << "none\n";
    return;
  }
  std::stable_sort(high.begin(), high.end(), [](const auto* a, const auto* b) {
    return std::fabs(a->rho) > std::fabs(b->rho);
  });
  for (const auto* c : high) out << fmt::format("{:<40} {:<40} {:>8.4f}\n", c->a, c->b, c->rho);
}

}  // namespace alidade::io::report
