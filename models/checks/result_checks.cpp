// Checks of a finished adjustment, each in a section of its own; see result_checks.hpp.
#include "alidade/models/checks/result_checks.hpp"

#include <cmath>
#include <cstdio>
#include <string>

// sigma0 far from 1, or one group's own sigma0 far from 1 (see result_checks.hpp). sigma0^2 = v^T P
// v / r estimates the factor by which the a priori variances are wrong; a group's own factor is its
// Foerstner estimate over the factor in use (GroupResult::estimated_factor / variance_factor, its
// v^T P v over its redundancy). The group farthest from 1 (on a log scale) is the likely culprit;
// its sigma ratio sqrt(factor) within a factor 1.5 of 10, 100 or 1000 (or their inverses) points at
// a unit: a sigma given in mm where m was meant is 1000 times too large, image sigmas in um read as
// mm likewise.

namespace alidade::models {
namespace {

constexpr double kLargestSigma0 = 3.0;
// A group's own sigma0 (the square root of its factor estimate) beyond 1/4 .. 4
// with a redundancy of 3 or more warns even when the others keep sigma0 near 1.
constexpr double kLargestGroupRatio = 4.0;
constexpr double kFewestGroupRedundancy = 3.0;
// Below one redundant component a group's factor estimate means nothing.
constexpr double kFewestNamedRedundancy = 1.0;

const GroupResult* farthest_group(const AdjustmentResult& result) {
  const GroupResult* farthest = nullptr;
  double distance = 0;
  for (const GroupResult& group : result.groups) {
    if (!(group.redundancy >= kFewestNamedRedundancy) || !(group.variance_factor > 0)) continue;
    const double d = std::abs(std::log(group.estimated_factor / group.variance_factor));
    if (std::isfinite(d) && d > distance) {
      farthest = &group;
      distance = d;
    }
  }
  return farthest;
}

// "(about 1000 times: a unit?)" when the ratio is near a power of ten.
std::string unit_hint(double ratio) {
  const double decades = std::round(std::log10(ratio));
  if (decades == 0 || std::abs(std::log10(ratio) - decades) > std::log10(1.5)) return "";
  char text[160];
  std::snprintf(
      text, sizeof text,
      " (about %g times: a sigma or a coordinate in the wrong unit, mm for m or um for mm?)",
      std::pow(10.0, decades));
  return text;
}

}  // namespace

void hint_at_sigma0(AdjustmentResult& result) {
  const double sigma0 = result.summary.sigma0;
  if (!result.summary.converged() || !(sigma0 > 0)) return;
  const GroupResult* group = farthest_group(result);
  const bool global = sigma0 > kLargestSigma0 || sigma0 < 1 / kLargestSigma0;
  const double group_ratio =
      group ? std::sqrt(group->estimated_factor / group->variance_factor) : 1.0;
  const bool one_group = group && group->redundancy >= kFewestGroupRedundancy &&
                         (group_ratio > kLargestGroupRatio || group_ratio < 1 / kLargestGroupRatio);
  if (!global && !one_group) return;
  char text[640];
  if (!group) {
    std::snprintf(text, sizeof text,
                  "sigma0 = %.4g, far from 1: the a priori sigmas do not fit the residuals (a "
                  "sigma in the wrong unit?)",
                  sigma0);
  } else {
    const double ratio = group_ratio;
    std::snprintf(text, sizeof text,
                  "sigma0 = %.4g, far from 1: the residuals of group %s are %.3g times its a "
                  "priori sigmas%s; check that group's sigmas and units (sigma record, sigma= of "
                  "its records)",
                  sigma0, group->name.c_str(), ratio, unit_hint(ratio).c_str());
  }
  result.warnings.push_back({"sigma0_units", text});
}

}  // namespace alidade::models

// A group that nothing checks (see result_checks.hpp): its redundancy share
// r / n (the sum of its redundancy numbers over its residual components)
// below 1 % with three or more components. Its residuals are then near
// zero whatever its errors, and no test sees them: either its a priori
// sigmas are far below those of the other groups (gps=0.05mm where 0.05 m
// was meant holds the projection centres fixed) or no other observation
// determines what it observes (the minimum control of a datum).

namespace alidade::models {
namespace {

constexpr double kSmallestShare = 0.01;
constexpr std::int64_t kFewestComponents = 3;

}  // namespace

void warn_about_groups_without_redundancy(AdjustmentResult& result) {
  if (!result.summary.converged()) return;
  for (const GroupResult& group : result.groups) {
    if (group.count < kFewestComponents) continue;
    const double share = group.redundancy / static_cast<double>(group.count);
    if (!(share < kSmallestShare)) continue;
    char text[480];
    std::snprintf(text, sizeof text,
                  "group %s: redundancy %.2f of its %lld components (share %.4f): nothing checks "
                  "it and no test sees its errors; its a priori sigmas far smaller than the other "
                  "groups' (a sigma in mm where m was meant?), or no other observation determines "
                  "what it observes",
                  group.name.c_str(), group.redundancy, static_cast<long long>(group.count), share);
    result.warnings.push_back({"group_without_redundancy", text});
  }
}

}  // namespace alidade::models

// vce=on: the groups whose redundancy is too small for their variance
// factor to mean anything keep their a priori factor (see result_checks.hpp,
// lsq/procedures/variance_components.hpp): the relative sigma of an
// estimated factor is sqrt(2 / r).

namespace alidade::models {

void warn_about_kept_variance_factors(AdjustmentResult& result) {
  const VarianceComponentResult& vce = result.variance_components;
  for (const std::string& group : vce.kept) {
    char text[400];
    std::snprintf(text, sizeof text,
                  "variance factor of %s not estimated: redundancy below %.0f (relative sigma of "
                  "the factor above %.2f), a priori factor kept; give the group more observations "
                  "or leave vce off",
                  group.c_str(), vce.minimum_redundancy, std::sqrt(2 / vce.minimum_redundancy));
    result.warnings.push_back({"variance_factor_kept", text});
  }
}

}  // namespace alidade::models
