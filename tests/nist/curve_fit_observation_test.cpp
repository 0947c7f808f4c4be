// Tests of nist/curve_fit_observation: sizes, zero residual on the curve,
// one residual by hand, the Jacobian as the function's gradient, and
// non-finite values reported as an undefined state.
#include "alidade/nist/curve_fit_observation.hpp"

#include "alidade/nist/nist_functions.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

namespace {

using alidade::nist::CurveFitObservation;
using alidade::nist::nist_function;

}  // namespace

TEST_CASE("curve_fit_observation: sizes follow the function") {
  const CurveFitObservation nelson(nist_function("Nelson"));
  CHECK(nelson.residual_size() == 1);
  REQUIRE(nelson.block_sizes().size() == 1);
  CHECK(nelson.block_sizes()[0] == 3);
  CHECK(nelson.data_size() == 3);  // x1, x2, y
  CHECK(nelson.kind() == "curve-fit Nelson");
}

TEST_CASE("curve_fit_observation: residual is f(x; b) - y") {
  // Misra1a: f = b1 * (1 - exp(-b2 x)); with b = (2, ln 2) and x = 1,
  // f = 2 * (1 - 1/2) = 1 exactly up to the rounding of exp and log.
  const CurveFitObservation model(nist_function("Misra1a"));
  const double b[] = {2.0, std::log(2.0)};
  const double* blocks[] = {b};
  double residual = 0;

  const double on_curve[] = {1.0, 1.0};
  REQUIRE(model.evaluate(on_curve, blocks, &residual, nullptr));
  CHECK(std::abs(residual) <= 1e-15);

  const double above[] = {1.0, 1.25};  // y above the curve: negative residual
  REQUIRE(model.evaluate(above, blocks, &residual, nullptr));
  CHECK(residual == Approx(-0.25).epsilon(1e-14));
}

TEST_CASE("curve_fit_observation: the Jacobian row is the function's gradient") {
  const auto f = nist_function("Rat43");
  const CurveFitObservation model(f);
  const std::vector<double> b{699.6, 5.28, 0.76, 1.28};
  const double* blocks[] = {b.data()};
  const double data[] = {8.0, 520.53};
  double residual = 0;
  double jacobian[4];
  double* jacobians[] = {jacobian};
  REQUIRE(model.evaluate(data, blocks, &residual, jacobians));
  std::vector<double> gradient(4);
  const double x[] = {8.0};
  CHECK(residual == f->evaluate(x, b, gradient.data()) - 520.53);
  for (int j = 0; j < 4; ++j) CHECK(jacobian[j] == gradient[j]);
}

TEST_CASE("curve_fit_observation: a non-finite value makes the state unusable") {
  // DanWood: f = b1 * x^b2 with x = 0 and b2 = -1 is infinite.
  const CurveFitObservation model(nist_function("DanWood"));
  const double b[] = {1.0, -1.0};
  const double* blocks[] = {b};
  const double data[] = {0.0, 1.0};
  double residual = 0;
  double jacobian[2];
  double* jacobians[] = {jacobian};
  CHECK_FALSE(model.evaluate(data, blocks, &residual, nullptr));
  CHECK_FALSE(model.evaluate(data, blocks, &residual, jacobians));
}
