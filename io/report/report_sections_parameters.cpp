// Report sections about parameters: auxiliary parameters (with the seed
// paper's boresight table), camera calibration, hypothesis tests and
// correlations.
#include "alidade/io/report/report_sections.hpp"

#include "alidade/io/report/angle_format.hpp"
#include "alidade/io/report/display_units.hpp"
#include "alidade/models/parameters/parameter_catalogue.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <string_view>
#include <vector>

namespace alidade::io::report {

namespace {

// The quantity of an auxiliary parameter (models/parameters/parameter_catalogue.hpp);
// nullopt for a name outside the catalogue, shown as a plain number.
using Quantity = std::optional<models::Quantity>;

struct Formatted {
  std::string given, value, difference, prior, sigma;
};

// A quantity in its display unit (display_units.hpp); `fine` with the
// precision of a sigma or a difference (angles in arc-seconds rather than
// D M S).
std::string format_quantity(Quantity quantity, double x, bool fine) {
  using Q = models::Quantity;
  if (!quantity) return fmt::format(fmt::runtime(fine ? "{:.3g}" : "{:.6g}"), x);
  const std::string_view unit = display_unit(*quantity).unit;
  const double shown = to_display(*quantity, x);
  switch (*quantity) {
    case Q::angle:
      return fine ? format_arcsec(x, 2) : format_dms(x, 2);
    case Q::angular_rate:
      return fmt::format("{:.4f}{}", shown, unit);
    case Q::velocity:
    case Q::time:
      return fmt::format("{:.6f}{}", shown, unit);
    case Q::scale:
      return fmt::format("{:.3f}{}", shown, unit);
    default:
      return fmt::format("{:.4f}{}", shown, unit);
  }
}

bool is_fixed(const models::ParameterResult& p) {
  return p.state == models::ParameterState::fixed;
}

const char* state_text(const models::ParameterResult& p) {
  return models::parameter_state_name(p.state);
}

Formatted format_auxiliary(const models::ParameterResult& p) {
  const Quantity quantity = models::quantity_of_parameter(p.name);
  const bool fixed = is_fixed(p);
  const bool weighted = p.state == models::ParameterState::weighted;
  return {format_quantity(quantity, p.given, false), format_quantity(quantity, p.value, false),
          fixed ? "-" : format_quantity(quantity, p.difference, true),
          weighted ? format_quantity(quantity, p.prior_sigma, true) : "-",
          fixed ? "-" : fmt::format("({})", format_quantity(quantity, p.sigma, true))};
}

std::string t_text(const models::ParameterResult& p) {
  return is_fixed(p) || p.sigma <= 0 ? "-" : fmt::format("{:.2f}", p.t_value);
}

// The catalogue's family of a single parameter; null for a name outside it.
const models::ParameterFamily* family_of(const models::ParameterResult& p) {
  const auto named = models::named_components(p.name);
  return named.size() == 1 ? named[0].family : nullptr;
}

bool is_camera(const models::ParameterResult& p) {
  if (!p.auxiliary) return false;
  const models::ParameterFamily* family = family_of(p);
  return family && family->owner == models::ParameterOwner::camera;
}

// The ICC paper's Table 2: one row per mount, omega phi kappa with sigmas.
void write_boresight_table(const models::AdjustmentResult& r, std::ostream& out) {
  std::map<std::string, std::array<const models::ParameterResult*, 3>> mounts;
  for (const auto& p : r.parameters) {
    if (!p.auxiliary) continue;
    const auto named = models::named_components(p.name);
    if (named.size() != 1 || named[0].family->id != models::ParameterFamilyId::mount_boresight)
      continue;
    mounts[named[0].instance][static_cast<std::size_t>(named[0].component)] = &p;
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

// A camera parameter in its display unit: c, x0, y0 in mm, Brown's
// coefficients in mm^-n, Ebner's in um.
Formatted format_calibration(const models::ParameterResult& p) {
  const auto quantity =
      models::quantity_of_parameter(p.name).value_or(models::Quantity::image_correction);
  const bool fixed = is_fixed(p);
  const bool weighted = p.state == models::ParameterState::weighted;
  const char* spec = "{:.4e}";
  if (quantity == models::Quantity::image_length) spec = "{:.4f}";
  if (quantity == models::Quantity::image_correction) spec = "{:.2f}";
  const auto text = [&](double x) {
    return fmt::format(fmt::runtime(spec), to_display(quantity, x)) +
           std::string(display_unit(quantity).unit);
  };
  return {text(p.given), text(p.value), fixed ? "-" : text(p.difference),
          weighted ? text(p.prior_sigma) : "-", fixed ? "-" : text(p.sigma)};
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
    if (!p.auxiliary || is_camera(p) || !is_fixed(p)) continue;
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
  if (!is_fixed(p)) return false;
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
  constexpr const char* kRow = "{:<40} {:>18} {:>18} {:>16} {:>16} {:>16} {:>9}  {}\n";
  out << fmt::format(fmt::runtime(kRow), "parameter", "given", "value", "difference", "prior",
                     "(sigma)", "t", "state");
  const std::vector<FixedFamily> families = fixed_families(r);
  for (const auto& p : r.parameters) {
    if (!p.auxiliary || is_camera(p) || folded(families, p)) continue;
    const auto f = format_auxiliary(p);
    out << fmt::format(fmt::runtime(kRow), p.name, f.given, f.value, f.difference, f.prior, f.sigma,
                       t_text(p), state_text(p));
  }
  write_fixed_families(families, out);
  out << "Angles in D M S with differences and sigmas in arc-seconds, drift rates per second;\n"
         "difference = value - given; prior = the a priori sigma of a weighted parameter;\n"
         "t = difference / sigma (H0: the given value holds).\n";
  write_boresight_table(r, out);
}

void write_camera_calibration(const models::AdjustmentResult& r, std::ostream& out) {
  if (std::none_of(r.parameters.begin(), r.parameters.end(), is_camera)) return;
  heading(out, "Camera calibration");
  constexpr const char* kRow = "{:<32} {:>20} {:>20} {:>20} {:>20} {:>20} {:>9}  {}\n";
  out << fmt::format(fmt::runtime(kRow), "parameter", "given", "value", "difference", "prior",
                     "sigma", "t", "state");
  for (const auto& p : r.parameters) {
    if (!is_camera(p)) continue;
    const auto f = format_calibration(p);
    out << fmt::format(fmt::runtime(kRow), p.name, f.given, f.value, f.difference, f.prior, f.sigma,
                       t_text(p), state_text(p));
  }
  out << "difference = value - given; prior = the a priori sigma of a weighted parameter;\n"
         "t = difference / sigma (H0: the given value holds).\n";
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
