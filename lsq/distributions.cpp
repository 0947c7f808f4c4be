// Incomplete gamma/beta and the distributions built on them (Pope's tau on
// Student's t); see distributions.hpp.
#include "alidade/lsq/distributions.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace alidade::lsq {
namespace {

constexpr double kEpsilon = 1e-15;
constexpr int kMaxTerms = 10000;

// Continued fraction for the incomplete gamma Q(a, x) (modified Lentz).
double gamma_q_fraction(double a, double x) {
  const double tiny = 1e-300;
  double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
  for (int i = 1; i < kMaxTerms; ++i) {
    const double an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1) < kEpsilon) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

double gamma_p_series(double a, double x) {
  double sum = 1 / a, term = sum, ap = a;
  for (int n = 1; n < kMaxTerms; ++n) {
    ap += 1;
    term *= x / ap;
    sum += term;
    if (std::abs(term) < std::abs(sum) * kEpsilon) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Continued fraction for the incomplete beta (modified Lentz).
double beta_fraction(double x, double a, double b) {
  const double tiny = 1e-300;
  const double qab = a + b, qap = a + 1, qam = a - 1;
  double c = 1, d = 1 - qab * x / qap;
  if (std::abs(d) < tiny) d = tiny;
  d = 1 / d;
  double h = d;
  for (int m = 1; m < kMaxTerms; ++m) {
    const int m2 = 2 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1) < kEpsilon) break;
  }
  return h;
}

// Inverts a monotone increasing CDF on (lo, hi) by bisection refined to
// full precision; the bracket grows until it contains the quantile.
template <class Cdf>
double invert(Cdf cdf, double p, double lo, double hi) {
  if (!(p > 0 && p < 1)) throw std::domain_error("quantile: p must lie in (0, 1)");
  while (cdf(hi) < p) hi *= 2;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (cdf(mid) < p)
      lo = mid;
    else
      hi = mid;
    if (hi - lo <= 1e-15 * std::abs(hi)) break;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double regularized_gamma_p(double a, double x) {
  if (x <= 0) return 0.0;
  if (x < a + 1) return gamma_p_series(a, x);
  return 1.0 - gamma_q_fraction(a, x);
}

double regularized_beta(double x, double a, double b) {
  if (x <= 0) return 0.0;
  if (x >= 1) return 1.0;
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1) / (a + b + 2)) return front * beta_fraction(x, a, b) / a;
  return 1.0 - front * beta_fraction(1 - x, b, a) / b;
}

double normal_cdf(double x) {
  return 0.5 * std::erfc(-x / std::sqrt(2.0));
}

double normal_quantile(double p) {
  if (!(p > 0 && p < 1)) throw std::domain_error("normal_quantile: p must lie in (0, 1)");
  // Newton on erfc from a rough start; erfc keeps relative accuracy in the tails.
  double x = p < 0.5 ? -std::sqrt(-2 * std::log(p)) : std::sqrt(-2 * std::log(1 - p));
  for (int i = 0; i < 100; ++i) {
    const double f = normal_cdf(x) - p;
    const double density = std::exp(-0.5 * x * x) / std::sqrt(2 * M_PI);
    const double step = f / density;
    x -= step;
    if (std::abs(step) < 1e-14 * std::max(1.0, std::abs(x))) break;
  }
  return x;
}

double chi_square_cdf(double x, double dof) {
  return regularized_gamma_p(0.5 * dof, 0.5 * x);
}

double chi_square_quantile(double p, double dof) {
  return invert([dof](double x) { return chi_square_cdf(x, dof); }, p, 0.0, dof + 10.0);
}

double student_t_cdf(double x, double dof) {
  const double tail = 0.5 * regularized_beta(dof / (dof + x * x), 0.5 * dof, 0.5);
  return x >= 0 ? 1.0 - tail : tail;
}

double student_t_quantile(double p, double dof) {
  if (p == 0.5) return 0.0;
  if (p < 0.5) return -student_t_quantile(1 - p, dof);
  return invert([dof](double x) { return student_t_cdf(x, dof); }, p, 0.0, 10.0);
}

double tau_quantile(double p, double redundancy) {
  if (!(redundancy > 1)) throw std::domain_error("tau_quantile: the redundancy must exceed 1");
  // tau = sqrt(r) t / sqrt(r - 1 + t^2), t ~ t(r - 1), increasing in t (Pope 1976).
  const double t = student_t_quantile(p, redundancy - 1);
  return std::sqrt(redundancy) * t / std::sqrt(redundancy - 1 + t * t);
}

double fisher_cdf(double x, double dof1, double dof2) {
  if (x <= 0) return 0.0;
  if (std::isinf(dof2)) return chi_square_cdf(x * dof1, dof1);
  return regularized_beta(dof1 * x / (dof1 * x + dof2), 0.5 * dof1, 0.5 * dof2);
}

double fisher_quantile(double p, double dof1, double dof2) {
  return invert([=](double x) { return fisher_cdf(x, dof1, dof2); }, p, 0.0, 10.0);
}

}  // namespace alidade::lsq
