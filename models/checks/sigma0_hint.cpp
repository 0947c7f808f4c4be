// sigma0 far from 1, or one group's own sigma0 far from 1 (see result_checks.hpp). sigma0^2 = v^T P
// v / r estimates the factor by which the a priori variances are wrong; a group's own factor is its
// Foerstner estimate over the factor in use (GroupResult::estimated_factor / variance_factor, its
// v^T P v over its redundancy). The group farthest from 1 (on a log scale) is the likely culprit;
// its sigma ratio sqrt(factor) within a factor 1.5 of 10, 100 or 1000 (or their inverses) points at
// a unit: a sigma given in mm where m was meant is 1000 times too large, image sigmas in um read as
// mm likewise.
#include "alidade/models/checks/result_checks.hpp"

#include <cmath>
#include <cstdio>
#include <string>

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
