// Distribution functions for the statistical tests: standard normal,
// chi-square, Student t, Pope's tau and Fisher F, with their quantiles. CDFs come from
// the regularised incomplete gamma and beta functions (series and continued
// fractions, relative accuracy ~1e-14); quantiles invert the CDFs by
// safeguarded Newton/bisection iteration.
#pragma once

namespace alidade::lsq {

double normal_cdf(double x);
double normal_quantile(double p);  // p in (0, 1)
double chi_square_cdf(double x, double dof);
double chi_square_quantile(double p, double dof);
double student_t_cdf(double x, double dof);
double student_t_quantile(double p, double dof);
// Pope's tau with r degrees of freedom, the residual standardised by the
// a posteriori sigma0 of its own adjustment: tau = sqrt(r) t / sqrt(r - 1 +
// t^2) with t ~ t(r - 1), |tau| < sqrt(r). The quantile is that of t
// transformed; r > 1.
double tau_quantile(double p, double redundancy);
double fisher_cdf(double x, double dof1, double dof2);
double fisher_quantile(double p, double dof1, double dof2);  // dof2 may be infinite

// Regularised incomplete gamma P(a, x) and beta I_x(a, b).
double regularized_gamma_p(double a, double x);
double regularized_beta(double x, double a, double b);

}  // namespace alidade::lsq
