// Quality of an adjustment: global test, reliability of every observation
// component, variance components per group, and tests of parameters.
//
// With v = f(x^) - l the residuals, P = Q_ll^-1 (group factors included),
// Q_xx the cofactors of the unknowns and A the Jacobian, the cofactors of
// the residuals are Q_vv = Q_ll - A Q_xx A^T. In whitened form
// (e = W v, W^T W = P) one observation's block is R = I - W A Q_xx A^T W^T,
// formed from the cofactor blocks of the parameter blocks it touches
// (Covariance), never from a dense inverse. For component i:
//   redundancy number r_i = (Q_vv P)_ii; w-test w_i = (P v)_i / sqrt((P Q_vv P)_ii) (a priori
//   sigma0 = 1); Pope's tau_i = w_i / sigma0^, distributed as tau(r), not normally
//   (tau_quantile, distributions.hpp); gross error g_i = -(P v)_i / (P Q_vv P)_ii; MDB
//   mdb_i = delta0 / sqrt((P Q_vv P)_ii); external ext_i = delta0 sqrt(P_ii / (P Q_vv P)_ii - 1)
//   (diagonal P: v_i / (sigma_i sqrt(r_i)), -v_i / r_i, delta0 sigma_i / sqrt(r_i), ...),
// with delta0 = z(1 - alpha0/2) + z(1 - beta) (4.13 for alpha0 = 0.001,
// beta = 0.20); ext_i is the MDB's effect on the unknowns, sqrt(dx^T N dx).
// The block test of an observation with m components is T = e^T R^-1 e,
// chi-square with m degrees of freedom. Rejected (inactive) observations are
// tested as predictions: R = I + W A Q_xx A^T W^T, sigma_pred,i = sqrt((Q_vv)_ii),
// w_i = v_i / sigma_pred,i, g_i = -v_i, mdb_i = delta0 sigma_pred,i, ext_i = 0, and
// their tau_i = w_i / sigma0^ is Student's t(r).
// Weighted parameters (priors) are observations too: their redundancy numbers
// complete the sum, sum r_i = redundancy.
#pragma once

#include "alidade/base/huge_pages.hpp"
#include "alidade/lsq/covariance.hpp"
#include "alidade/lsq/problem.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace alidade::lsq {

struct TestSettings {
  double alpha = 0.001;       // global test, parameter tests (two-sided where applicable)
  double alpha0 = 0.001;      // w-test of one observation component
  double beta = 0.20;         // 1 - power for the minimal detectable bias
  double delta0() const;      // z(1 - alpha0/2) + z(1 - beta)
  double w_critical() const;  // z(1 - alpha0/2): 3.29 for alpha0 = 0.001
  std::string validate() const;
};

// sigma0^2 = v^T P v / r against chi-square(r) / r, two-sided.
struct GlobalTest {
  double statistic = 0;  // sigma0^2 a posteriori (a priori sigma0 = 1)
  double lower = 0, upper = 0;
  bool passed = false;
  double degrees_of_freedom = 0;
};
GlobalTest global_test(double vtpv, double redundancy, double alpha);

struct Reliability {
  // Components of observation i are first[i] .. first[i] + m_i - 1.
  base::LargeVector<std::int64_t> first;
  base::LargeVector<double> residual;    // v, observation units (computed - observed)
  base::LargeVector<double> sigma_v;     // sqrt((Q_vv)_ii), observation units, a priori sigma0
  base::LargeVector<double> redundancy;  // r_i (0 for rejected observations)
  base::LargeVector<double> w;
  base::LargeVector<double> tau;
  base::LargeVector<double> gross_error;      // observation units
  base::LargeVector<double> mdb;              // observation units
  base::LargeVector<double> external;         // unitless (in sigmas of the unknowns)
  base::LargeVector<double> block_test;       // per observation: T = e^T R^-1 e
  base::LargeVector<double> weighted_square;  // per observation: e^T e, its share of v^T P v
  // Weighted parameter components (priors): redundancy numbers, for the total.
  std::vector<double> prior_redundancy;
  double total_redundancy() const;
};

// `sigma0` is the a posteriori sigma0 (for tau). Throws CofactorsUnavailable
// when a rejected observation cannot be tested as a prediction because
// `covariance` holds no cofactor block of two of the blocks it touches.
Reliability compute_reliability(const Problem& problem, const Covariance& covariance, double sigma0,
                                const TestSettings& settings);

struct GroupStatistics {
  std::string name;
  std::int64_t count = 0;       // active residual components
  double redundancy = 0;        // sum of r_i over the group
  double vtpv = 0;              // the group's share of v^T P v (current weights)
  double variance_factor = 1;   // the factor in use
  double estimated_factor = 1;  // Foerstner: factor * vtpv / redundancy
};
std::vector<GroupStatistics> group_statistics(const Problem& problem,
                                              const Reliability& reliability);

// F-test of H x = w: T = (Hx - w)^T (H Qxx H^T)^-1 (Hx - w) / (h sigma0^2) ~ F(h, r).
// A single row is the t-test (T = t^2).
struct HypothesisTest {
  double statistic = 0;
  double critical = 0;  // F(1 - alpha; h, r)
  double p_value = 0;
  bool rejected = false;  // H0 (H x = w) rejected: the parameters are significant
  int rows = 0;
  double redundancy = 0;
};
HypothesisTest f_test(const Eigen::MatrixXd& H, const Eigen::VectorXd& w, const Eigen::VectorXd& x,
                      const Eigen::MatrixXd& Qxx, double sigma0, double redundancy, double alpha);

}  // namespace alidade::lsq
