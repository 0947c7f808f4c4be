// Global test, reliability, group statistics and F-tests; see statistics.hpp.
#include "lsq/statistics.hpp"

#include "lsq/distributions.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <cmath>
#include <numeric>
#include <stdexcept>

namespace alidade::lsq {

double TestSettings::w_critical() const {
  return normal_quantile(1 - alpha0 / 2);
}
double TestSettings::delta0() const {
  return w_critical() + normal_quantile(1 - beta);
}

std::string TestSettings::validate() const {
  if (!(alpha > 0 && alpha < 0.5)) return "alpha must lie in (0, 0.5)";
  if (!(alpha0 > 0 && alpha0 < 0.5)) return "alpha0 must lie in (0, 0.5)";
  if (!(beta > 0 && beta < 0.5)) return "beta must lie in (0, 0.5)";
  return {};
}

GlobalTest global_test(double vtpv, double redundancy, double alpha) {
  GlobalTest test;
  test.degrees_of_freedom = redundancy;
  if (redundancy <= 0) return test;
  test.statistic = vtpv / redundancy;
  test.lower = chi_square_quantile(alpha / 2, redundancy) / redundancy;
  test.upper = chi_square_quantile(1 - alpha / 2, redundancy) / redundancy;
  test.passed = test.statistic >= test.lower && test.statistic <= test.upper;
  return test;
}

double Reliability::total_redundancy() const {
  return std::accumulate(redundancy.begin(), redundancy.end(), 0.0) +
         std::accumulate(prior_redundancy.begin(), prior_redundancy.end(), 0.0);
}

Reliability compute_reliability(const Problem& problem, const Covariance& covariance, double sigma0,
                                const TestSettings& settings) {
  Reliability out;
  const auto n = problem.observation_count();
  out.first.resize(n);
  std::int64_t components = 0;
  for (ObservationId i = 0; i < n; ++i) {
    out.first[i] = components;
    components += problem.residual_size(i);
  }
  for (auto* v : {&out.residual, &out.sigma_v, &out.redundancy, &out.w, &out.tau, &out.gross_error,
                  &out.mdb, &out.external})
    v->assign(components, 0.0);
  out.block_test.assign(n, 0.0);
  out.weighted_square.assign(n, 0.0);
  const double delta0 = settings.delta0();

#pragma omp parallel for schedule(dynamic, 256)
  for (ObservationId i = 0; i < n; ++i) {
    const auto blocks = problem.observation_blocks(i);
    const int m = problem.residual_size(i);
    const int nk = static_cast<int>(blocks.size());
    std::vector<Eigen::MatrixXd> J(nk);
    std::vector<double*> pointers(nk, nullptr);
    for (int k = 0; k < nk; ++k) {
      if (problem.is_block_fixed(blocks[k])) continue;
      J[k].resize(problem.block_size(blocks[k]), m);  // column-major n x m = row-major m x n
      pointers[k] = J[k].data();
    }
    Eigen::VectorXd v(m);
    problem.evaluate(i, v.data(), pointers.data());
    const auto& record = problem.observation(i);
    const Eigen::MatrixXd W =
        problem.whitening(i) / std::sqrt(problem.variance_factor(record.group));
    const Eigen::VectorXd e = W * v;
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(m, m);
    std::vector<Eigen::MatrixXd> WA(nk);
    for (int k = 0; k < nk; ++k)
      if (pointers[k]) WA[k] = W * J[k].transpose();
    for (int a = 0; a < nk; ++a) {
      if (!pointers[a]) continue;
      for (int b = 0; b < nk; ++b) {
        if (!pointers[b]) continue;
        M.noalias() += WA[a] * covariance.cofactor(blocks[a], blocks[b]) * WA[b].transpose();
      }
    }
    const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(m, m);
    const Eigen::MatrixXd R =
        record.active ? Eigen::MatrixXd(identity - M) : Eigen::MatrixXd(identity + M);
    const Eigen::MatrixXd W_inverse = W.triangularView<Eigen::Lower>().solve(identity);
    const Eigen::MatrixXd QvvP = W_inverse * R * W;
    const Eigen::MatrixXd Qvv = W_inverse * R * W_inverse.transpose();
    const Eigen::MatrixXd PQvvP = W.transpose() * R * W;
    const Eigen::MatrixXd P = W.transpose() * W;
    const Eigen::VectorXd Pv = W.transpose() * e;
    out.weighted_square[i] = e.squaredNorm();
    out.block_test[i] = e.dot(R.ldlt().solve(e));
    for (int c = 0; c < m; ++c) {
      const auto k = out.first[i] + c;
      const double pqp = PQvvP(c, c);
      out.residual[k] = v[c];
      out.sigma_v[k] = std::sqrt(std::max(Qvv(c, c), 0.0));
      out.redundancy[k] = record.active ? QvvP(c, c) : 0.0;
      if (pqp > 0) {
        out.w[k] = Pv[c] / std::sqrt(pqp);
        out.tau[k] = sigma0 > 0 ? out.w[k] / sigma0 : 0.0;
        out.gross_error[k] = -Pv[c] / pqp;
        out.mdb[k] = delta0 / std::sqrt(pqp);
        out.external[k] = delta0 * std::sqrt(std::max(P(c, c) / pqp - 1.0, 0.0));
      }
    }
  }
  for (BlockId b = 0; b < problem.block_count(); ++b) {
    bool weighted = false;
    for (int c = 0; c < problem.block_size(b); ++c)
      weighted = weighted || problem.state(b, c) == ComponentState::weighted;
    if (!weighted) continue;
    const Eigen::MatrixXd Q = covariance.cofactor(b, b);
    for (int c = 0; c < problem.block_size(b); ++c)
      if (problem.state(b, c) == ComponentState::weighted) {
        const double s = problem.prior_sigma(b, c);
        out.prior_redundancy.push_back(1.0 - Q(c, c) / (s * s));
      }
  }
  return out;
}

std::vector<GroupStatistics> group_statistics(const Problem& problem,
                                              const Reliability& reliability) {
  std::vector<GroupStatistics> groups(problem.group_count());
  for (GroupId g = 0; g < problem.group_count(); ++g) {
    groups[g].name = problem.group_name(g);
    groups[g].variance_factor = problem.variance_factor(g);
  }
  for (ObservationId i = 0; i < problem.observation_count(); ++i) {
    const auto& record = problem.observation(i);
    if (!record.active) continue;
    auto& group = groups[record.group];
    const int m = problem.residual_size(i);
    group.count += m;
    group.vtpv += reliability.weighted_square[i];
    for (int c = 0; c < m; ++c)
      group.redundancy += reliability.redundancy[reliability.first[i] + c];
  }
  for (auto& group : groups)
    group.estimated_factor = group.redundancy > 0
                                 ? group.variance_factor * group.vtpv / group.redundancy
                                 : group.variance_factor;
  return groups;
}

HypothesisTest f_test(const Eigen::MatrixXd& H, const Eigen::VectorXd& w, const Eigen::VectorXd& x,
                      const Eigen::MatrixXd& Qxx, double sigma0, double redundancy, double alpha) {
  if (H.cols() != x.size() || H.rows() != w.size() || Qxx.rows() != x.size() ||
      Qxx.cols() != x.size())
    throw std::invalid_argument("f_test: H, w, x and Qxx do not fit together");
  HypothesisTest test;
  test.rows = static_cast<int>(H.rows());
  test.redundancy = redundancy;
  const Eigen::VectorXd d = H * x - w;
  const Eigen::MatrixXd M = H * Qxx * H.transpose();
  Eigen::LDLT<Eigen::MatrixXd> ldlt(M);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().array() > 0).all())
    throw std::invalid_argument("f_test: H Qxx H^T is singular (dependent hypothesis rows?)");
  test.statistic = d.dot(ldlt.solve(d)) / (test.rows * sigma0 * sigma0);
  test.critical = fisher_quantile(1 - alpha, test.rows, redundancy);
  test.p_value = 1 - fisher_cdf(test.statistic, test.rows, redundancy);
  test.rejected = test.statistic > test.critical;
  return test;
}

}  // namespace alidade::lsq
