// The guard on rejections (data snooping, robust suspects; adjust
// snooping=on): rejections are meant for a few blunders in good data, and
// when they take something else they quietly bend the result (a boresight
// arc-minutes off after the IMU group was rejected epoch by epoch, with the
// global test passing on what is left). After the last solve it warns when
//   group_rejections:     a group lost more than `adjust max_rejected_share=`
//                         (default 0.2) of its observations;
//   photo_rejections:     three or more rejections fall on one photo and they
//                         are half of all rejections or of the photo's
//                         observations;
//   sensor_rejections:    three or more rejections, more than half of them in
//                         one group that holds less than a quarter of the
//                         observations;
//   too_many_rejections:  more rejections than alpha alone produces with
//                         probability 99.9 % (rejection_check.hpp).
// The warnings name the group or photo and the likely cause; the
// RejectionCheck is stored in the result for the report.
#pragma once

#include "alidade/models/pipeline/adjustment_result.hpp"
#include "alidade/models/problem_builder.hpp"

namespace alidade::models {

// The 0.999 quantile of Binomial(n, p): the least k with P(X > k) <= 0.001.
std::int64_t binomial_upper_bound(std::int64_t n, double p);

// Fills result.rejection_check and appends the warnings above to result.warnings.
void guard_rejections(const BlockProblem& built, AdjustmentResult& result);

}  // namespace alidade::models
