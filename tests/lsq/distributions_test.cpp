// Quantiles against tabulated values (Abramowitz & Stegun; standard
// statistical tables, given to 4-5 significant digits, hence the tolerances).
#include "alidade/lsq/distributions.hpp"
#include "alidade/lsq/statistics.hpp"

#include <catch2/catch.hpp>

using namespace alidade::lsq;

TEST_CASE("normal quantiles match the tables", "[lsq][distributions]") {
  CHECK(normal_quantile(0.975) == Approx(1.959964).epsilon(1e-6));
  CHECK(normal_quantile(0.9995) == Approx(3.290527).epsilon(1e-6));
  CHECK(normal_quantile(0.80) == Approx(0.841621).epsilon(1e-6));
  CHECK(normal_quantile(0.025) == Approx(-1.959964).epsilon(1e-6));
  CHECK(normal_cdf(normal_quantile(1e-10)) == Approx(1e-10).epsilon(1e-9));
}

TEST_CASE("delta0 is 4.13 for alpha0 = 0.001 and beta = 0.20", "[lsq][distributions]") {
  TestSettings settings;
  CHECK(settings.delta0() == Approx(4.1321).epsilon(1e-4));
  CHECK(settings.w_critical() == Approx(3.2905).epsilon(1e-4));
}

TEST_CASE("chi-square quantiles match the tables", "[lsq][distributions]") {
  CHECK(chi_square_quantile(0.975, 10) == Approx(20.4832).epsilon(1e-5));
  CHECK(chi_square_quantile(0.025, 10) == Approx(3.24697).epsilon(1e-5));
  CHECK(chi_square_quantile(0.95, 1) == Approx(3.84146).epsilon(1e-5));
  CHECK(chi_square_quantile(0.999, 3) == Approx(16.2662).epsilon(1e-5));
  CHECK(chi_square_quantile(0.5, 1000) == Approx(999.3335).epsilon(1e-6));
}

TEST_CASE("Student t and Fisher F quantiles match the tables", "[lsq][distributions]") {
  CHECK(student_t_quantile(0.975, 10) == Approx(2.22814).epsilon(1e-5));
  CHECK(student_t_quantile(0.995, 5) == Approx(4.03214).epsilon(1e-5));
  CHECK(fisher_quantile(0.95, 3, 20) == Approx(3.09839).epsilon(1e-5));
  CHECK(fisher_quantile(0.99, 2, 10) == Approx(7.55943).epsilon(1e-5));
  // F(h, infinity) = chi-square(h) / h.
  CHECK(fisher_quantile(0.95, 3, std::numeric_limits<double>::infinity()) ==
        Approx(7.81473 / 3).epsilon(1e-5));
  // t^2 with r degrees of freedom is F(1, r).
  CHECK(fisher_quantile(0.95, 1, 12) ==
        Approx(std::pow(student_t_quantile(0.975, 12), 2)).epsilon(1e-9));
}
