// Tests of nist/nist_runner's scoring: the log relative error and its minimum.
#include "alidade/nist/nist_runner.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

using alidade::nist::log_relative_error;
using alidade::nist::min_log_relative_error;

TEST_CASE("nist_runner: LRE counts the correct significant digits") {
  // |x - c| / |c| = 1e-7 up to the rounding of 1 + 1e-7 (a few 1e-16 relative).
  CHECK(log_relative_error(1 + 1e-7, 1) == Approx(7).margin(1e-8));
  CHECK(log_relative_error(-250.0 * (1 + 1e-3), -250.0) == Approx(3).margin(1e-10));
  CHECK(log_relative_error(2.5e-9 * (1 - 1e-5), 2.5e-9) == Approx(5).margin(1e-8));
}

TEST_CASE("nist_runner: LRE is clamped to [0, 11] and 0 for non-finite estimates") {
  CHECK(log_relative_error(3.0, 3.0) == 11);
  CHECK(log_relative_error(1 + 1e-13, 1) == 11);
  CHECK(log_relative_error(10.0, 1.0) == 0);
  CHECK(log_relative_error(-1.0, 1.0) == 0);
  CHECK(log_relative_error(std::numeric_limits<double>::quiet_NaN(), 1.0) == 0);
  CHECK(log_relative_error(std::numeric_limits<double>::infinity(), 1.0) == 0);
}

TEST_CASE("nist_runner: a run's LRE is the minimum over the parameters") {
  const std::vector<double> certified{1.0, 2.0, 4.0};
  const std::vector<double> estimates{1.0, 2.0 * (1 + 1e-6), 4.0 * (1 + 1e-9)};
  CHECK(min_log_relative_error(estimates, certified) == Approx(6).margin(1e-8));
  CHECK(min_log_relative_error(certified, certified) == 11);
}
