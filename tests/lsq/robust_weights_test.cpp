// Tests of lsq/robust_weights: Huber and Danish weights against values worked
// out by hand, continuity at the threshold, monotonicity of the weight and
// the shape of the influence t w(t), the floor, and the standardised
// residual of an observation from its w-test values.
#include "alidade/lsq/robust_weights.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace alidade::lsq;

TEST_CASE("Huber weights: 1 within k, k/t beyond", "[lsq][robust]") {
  CHECK(huber_weight(0.0, 1.5) == 1.0);
  CHECK(huber_weight(1.5, 1.5) == 1.0);
  CHECK(huber_weight(3.0, 1.5) == Approx(0.5).epsilon(1e-15));
  CHECK(huber_weight(-3.0, 1.5) == Approx(0.5).epsilon(1e-15));  // the sign does not matter
  CHECK(huber_weight(30.0, 1.5) == Approx(0.05).epsilon(1e-15));
}

TEST_CASE("Danish weights: 1 within c, exp(1 - (t/c)^2) beyond", "[lsq][robust]") {
  CHECK(danish_weight(0.0, 3.0) == 1.0);
  CHECK(danish_weight(3.0, 3.0) == 1.0);
  CHECK(danish_weight(4.5, 3.0) == Approx(std::exp(-1.25)).epsilon(1e-15));  // 0.28650
  CHECK(danish_weight(6.0, 3.0) == Approx(std::exp(-3.0)).epsilon(1e-15));   // 0.04979
  CHECK(danish_weight(-6.0, 3.0) == Approx(std::exp(-3.0)).epsilon(1e-15));
  // A gross error of 10 sigma: exp(1 - 100/9) = 4.06e-5.
  CHECK(danish_weight(10.0, 3.0) == Approx(4.0626e-5).epsilon(1e-4));
}

TEST_CASE("robust weights are continuous at the threshold", "[lsq][robust]") {
  // Just beyond the threshold the weights differ from 1 by O(eps): Huber by
  // eps/k, Danish by 2 eps/c. With eps = 1e-9 both stay below 1e-8.
  const double eps = 1e-9;
  CHECK(std::abs(huber_weight(1.5 + eps, 1.5) - 1) < 1e-8);
  CHECK(std::abs(danish_weight(3.0 + eps, 3.0) - 1) < 1e-8);
  CHECK(std::abs(danish_weight(2.0 + eps, 2.0) - 1) < 1e-8);
}

TEST_CASE(
    "robust weights do not increase with t: Huber's influence is bounded and Danish redescends",
    "[lsq][robust]") {
  for (const auto function : {RobustFunction::huber, RobustFunction::danish}) {
    RobustSettings settings;
    settings.function = function;
    double previous = 1;
    for (double t = 0; t <= 50; t += 0.01) {
      const double w = robust_weight(t, settings);
      INFO("t " << t);
      CHECK(w <= previous);
      CHECK(w > 0);
      CHECK(w <= 1);
      if (function == RobustFunction::huber) CHECK(t * w <= settings.huber_k + 1e-12);
      previous = w;
    }
  }
  // The Danish influence t w(t) peaks beyond c and falls to nearly 0.
  CHECK(10 * danish_weight(10, 3) < 1e-3);
  CHECK(30 * huber_weight(30, 1.5) == Approx(1.5));
}

TEST_CASE("robust weights are floored and the settings validated", "[lsq][robust]") {
  RobustSettings settings;
  CHECK(settings.validate().empty());
  CHECK(robust_weight(1e3, settings) == settings.floor);
  settings.function = RobustFunction::huber;
  CHECK(settings.constant() == 1.5);
  settings.function = RobustFunction::danish;
  CHECK(settings.constant() == 3.0);
  settings.danish_c = 0;
  CHECK_FALSE(settings.validate().empty());
  settings.danish_c = 3;
  settings.floor = 0;
  CHECK_FALSE(settings.validate().empty());
}

TEST_CASE("standardised residual: largest |w| of the observation over sqrt(weight)",
          "[lsq][robust]") {
  // Observation 0 has two components, observation 1 three, the last one.
  Reliability r;
  r.first = {0, 2};
  r.w = {1.0, -2.0, 0.5, std::numeric_limits<double>::quiet_NaN(), -4.0};
  CHECK(standardised_residual(r, 0, 1.0) == 2.0);
  CHECK(standardised_residual(r, 1, 1.0) == 4.0);
  // Down-weighted by 0.25: w = sqrt(0.25) |v| / (s sqrt(r)), so t = |w| / 0.5.
  CHECK(standardised_residual(r, 1, 0.25) == 8.0);
}
