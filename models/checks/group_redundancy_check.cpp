// A group that nothing checks (see result_checks.hpp): its redundancy share
// r / n (the sum of its redundancy numbers over its residual components)
// below 1 % with three or more components. Its residuals are then near
// zero whatever its errors, and no test sees them: either its a priori
// sigmas are far below those of the other groups (gps=0.05mm where 0.05 m
// was meant holds the projection centres fixed) or no other observation
// determines what it observes (the minimum control of a datum).
#include "alidade/models/checks/result_checks.hpp"

#include <cmath>
#include <cstdio>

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
