// Tests of binomial_upper_bound (models/pipeline/rejection_guard.hpp), the
// number of rejections alpha alone exceeds with probability at most 0.1 %,
// against the binomial distribution summed term by term in long double
// (independent of the regularised incomplete beta function the code uses).
#include "alidade/models/pipeline/rejection_guard.hpp"

#include <catch2/catch.hpp>

#include <cmath>

namespace {

// P(X > k) for X ~ Binomial(n, p), by summing the probabilities up to k.
long double binomial_tail_above(std::int64_t n, long double p, std::int64_t k) {
  long double term = std::pow(1 - p, static_cast<long double>(n));  // P(X = 0)
  long double cumulative = term;
  for (std::int64_t j = 1; j <= k; ++j) {
    term *= static_cast<long double>(n - j + 1) / static_cast<long double>(j) * p / (1 - p);
    cumulative += term;
  }
  return 1 - cumulative;
}

}  // namespace

TEST_CASE("rejection guard: the binomial bound is the least k with P(X > k) <= 0.001") {
  for (const auto& [n, p] : {std::pair<std::int64_t, double>{458, 0.001},
                             {4270, 0.001},
                             {100000, 0.001},
                             {2000, 0.01},
                             {50, 0.05}}) {
    const std::int64_t k = alidade::models::binomial_upper_bound(n, p);
    INFO("n = " << n << ", p = " << p << ", bound " << k);
    CHECK(binomial_tail_above(n, p, k) <= 1e-3L);
    CHECK(binomial_tail_above(n, p, k - 1) > 1e-3L);
  }
  CHECK(alidade::models::binomial_upper_bound(0, 0.001) == 0);
}
