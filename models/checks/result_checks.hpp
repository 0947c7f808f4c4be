// Checks of a finished adjustment (docs/troubleshooting.md), appending
// warnings to the result:
//   sigma0_units:          sigma0 outside 1/3 .. 3, or a group's own sigma0
//                          outside 1/4 .. 4 with a redundancy of 3 or more
//                          (sigma0 section of result_checks.cpp): the a priori sigmas do not fit
//                          the residuals; the group
//                          whose own sigma0 is farthest from 1 is named, and a
//                          ratio near a power of ten is called a unit mistake;
//   group_without_redundancy: a group of three or more components with less
//                          than 1 % of them redundant (its section of result_checks.cpp):
//                          nothing checks it, its sigmas far below the
//                          others' (a unit) or nothing else observes what it does;
//   variance_factor_kept:  vce=on and a group's redundancy too small for
//                          its factor (its section of result_checks.cpp).
#pragma once

#include "alidade/models/pipeline/adjustment_result.hpp"

namespace alidade::models {

void hint_at_sigma0(AdjustmentResult& result);
void warn_about_groups_without_redundancy(AdjustmentResult& result);
void warn_about_kept_variance_factors(AdjustmentResult& result);

}  // namespace alidade::models
