// Quantiles against tabulated values (Abramowitz & Stegun; standard
// statistical tables, given to 4-5 significant digits, hence the tolerances);
// Pope's tau against its density and against simulated straight-line fits.
#include "alidade/lsq/distributions.hpp"
#include "alidade/lsq/statistics.hpp"

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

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

namespace {

// P(tau > c) from Pope's density f(tau) = Gamma(r/2) / (sqrt(pi r)
// Gamma((r-1)/2)) (1 - tau^2/r)^((r-3)/2) on |tau| < sqrt(r), integrated
// numerically, independent of Student's t: with tau = sqrt(r) sin(theta)
// the tail is K int_{asin(c/sqrt(r))}^{pi/2} cos^(r-2)(theta) d theta,
// K = Gamma(r/2) / (sqrt(pi) Gamma((r-1)/2)), a smooth integrand for r >= 2
// (Simpson's rule, 20000 intervals: error far below 1e-12).
double tau_upper_tail_by_density(double c, double r) {
  const double a = std::asin(c / std::sqrt(r)), b = M_PI / 2;
  const int intervals = 20000;
  const double h = (b - a) / intervals;
  const auto f = [r](double theta) { return std::pow(std::cos(theta), r - 2); };
  double sum = f(a) + f(b);
  for (int i = 1; i < intervals; ++i) sum += (i % 2 ? 4 : 2) * f(a + i * h);
  const double k = std::exp(std::lgamma(r / 2) - std::lgamma((r - 1) / 2)) / std::sqrt(M_PI);
  return k * sum * h / 3;
}

// One straight-line fit y = a + b x to n points x = 0 .. n-1 with standard
// normal noise (sigma 1 a priori): tau = v / (s0 sqrt(q_vv)) of the last
// point, s0^2 = v^T v / (n - 2), the a posteriori sigma0 of the same fit.
double tau_of_last_point(int n, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, 1.0);
  Eigen::MatrixXd A(n, 2);
  Eigen::VectorXd y(n);
  for (int j = 0; j < n; ++j) {
    A(j, 0) = 1;
    A(j, 1) = j;
    y[j] = 2.0 - 0.5 * j + noise(rng);
  }
  const Eigen::MatrixXd Qxx = (A.transpose() * A).inverse();
  const Eigen::VectorXd v = A * (Qxx * (A.transpose() * y)) - y;
  const double s0 = std::sqrt(v.squaredNorm() / (n - 2));
  const double qvv = 1 - A.row(n - 1) * Qxx * A.row(n - 1).transpose();
  return v[n - 1] / (s0 * std::sqrt(qvv));
}

}  // namespace

TEST_CASE("Pope's tau quantile against the tau density", "[lsq][distributions]") {
  for (const double r : {2.0, 3.0, 4.0, 10.0, 90.0, 262.0})
    for (const double p : {0.975, 0.995, 0.9995}) {
      const double c = tau_quantile(p, r);
      CHECK(c < std::sqrt(r));  // |tau| <= sqrt(r)
      // The quantile inverts the incomplete beta (relative accuracy ~1e-14)
      // and the integration is exact to ~1e-12: 1e-9 of the tail.
      CHECK(tau_upper_tail_by_density(c, r) == Approx(1 - p).epsilon(1e-9));
    }
  // Towards r -> infinity tau becomes normal: its quantile approaches z from below.
  CHECK(tau_quantile(0.9995, 1e6) == Approx(normal_quantile(0.9995)).epsilon(1e-5));
  CHECK(tau_quantile(0.9995, 262) < normal_quantile(0.9995));
  // The values docs/adjustment.md quotes (section 7), to their 5 digits.
  CHECK(tau_quantile(0.9995, 262) == Approx(3.2660).margin(5e-5));
  CHECK(tau_quantile(0.9995, 90) == Approx(3.2192).margin(5e-5));
  CHECK(tau_quantile(0.9995, 4) == Approx(1.9823).margin(5e-5));
}

TEST_CASE("Pope's tau rejects alpha of simulated straight-line fits", "[lsq][distributions]") {
  // 6 points, r = 4, where tau differs most from a normal variate; 20000
  // fits (one tested point each, so independent draws); alpha = 0.05
  // two-sided, 1000 rejections expected. The count is binomial(20000, 0.05):
  // sigma = sqrt(20000 0.05 0.95) = 30.8, the tolerance 4 sigma (a fixed
  // seed; a correct critical value fails it with probability 6e-5).
  const int n = 6, draws = 20000;
  const double r = n - 2, alpha = 0.05;
  const double tau_critical = tau_quantile(1 - alpha / 2, r);
  const double z_critical = normal_quantile(1 - alpha / 2);
  std::mt19937_64 rng(20240601);
  int rejected_tau = 0, rejected_z = 0;
  for (int i = 0; i < draws; ++i) {
    const double tau = std::abs(tau_of_last_point(n, rng));
    rejected_tau += tau > tau_critical;
    rejected_z += tau > z_critical;
  }
  const double expected = alpha * draws, sigma = std::sqrt(draws * alpha * (1 - alpha));
  CHECK(std::abs(rejected_tau - expected) < 4 * sigma);
  // The normal critical value (1.96) is wrong for tau: it rejects about
  // 0.3 % (P(|t(3)| > 8.5)), far outside the band.
  CHECK(rejected_z < expected - 20 * sigma);
}
