// What the rejections of data snooping (and of robust reweighting with
// snooping=on) are compared with: the number alpha alone would produce.
// Under H0 (no gross error, the a priori weights right) each tested residual
// component exceeds the w-test's critical value with probability alpha0, so
// n tested components give alpha0 * n rejections on average and, with
// probability 99.9 %, at most the 0.999 quantile of Binomial(n, alpha0).
// (A rejection takes a whole observation, its largest |w| over its
// components: the component count is the number of chances.)
#pragma once

#include <cstdint>

namespace alidade::models {

struct RejectionCheck {
  bool performed = false;        // snooping=on
  std::int64_t tested = 0;       // residual components tested (active and rejected)
  double alpha0 = 0;             // of the w-test
  double expected = 0;           // alpha0 * tested
  std::int64_t upper_bound = 0;  // 0.999 quantile of Binomial(tested, alpha0)
  std::int64_t rejected = 0;     // observations rejected
};

}  // namespace alidade::models
