// Global test, reliability, group statistics and F-tests; see statistics.hpp.
#include "alidade/lsq/statistics.hpp"

#include "alidade/lsq/distributions.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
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

namespace {

// Per-thread buffers of compute_reliability, reused from one observation to
// the next (no allocation while the sizes stay the same; the products go
// through the corners of buffers of the largest sizes).
struct ObservationScratch {
  ObservationScratch(int max_rows, int max_block)
      : T(max_rows, max_block), MT(max_rows, max_rows) {}
  std::vector<Eigen::MatrixXd> J;   // per touched block: n_k x m (= row-major m x n_k)
  std::vector<Eigen::MatrixXd> WA;  // per touched block: W A_k, m x n_k
  std::vector<double*> pointers;    // into J, null for fixed blocks
  Eigen::MatrixXd T, MT;            // m x n_b and m x m corners used
  Eigen::MatrixXd W, Q, M;
  Eigen::VectorXd v;
};

using ConstMap = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>;

// Residual s.v, whitening s.W (group factor included) and
// s.M = W A Q_xx A^T W^T of observation i at the problem's state. The
// Jacobian columns of fixed components are zeroed, which has the effect of
// their zero cofactors, so the stored cofactor blocks are read in place.
void observation_cofactors(const Problem& problem, const Covariance& covariance,
                           const std::vector<char>& has_fixed_component, ObservationId i,
                           ObservationScratch& s) {
  const auto blocks = problem.observation_blocks(i);
  const int m = problem.residual_size(i);
  const int nk = static_cast<int>(blocks.size());
  if (static_cast<int>(s.J.size()) < nk) {
    s.J.resize(nk);
    s.WA.resize(nk);
  }
  s.pointers.assign(nk, nullptr);
  for (int k = 0; k < nk; ++k) {
    if (problem.is_block_fixed(blocks[k])) continue;
    s.J[k].resize(problem.block_size(blocks[k]), m);
    s.pointers[k] = s.J[k].data();
  }
  s.v.resize(m);
  problem.evaluate(i, s.v.data(), s.pointers.data());
  s.W = problem.whitening(i) / std::sqrt(problem.variance_factor(problem.observation(i).group));
  for (int k = 0; k < nk; ++k) {
    if (!s.pointers[k]) continue;
    if (has_fixed_component[blocks[k]])
      for (int c = 0; c < problem.block_size(blocks[k]); ++c)
        if (problem.state(blocks[k], c) == ComponentState::fixed) s.J[k].row(c).setZero();
    s.WA[k].noalias() = s.W.lazyProduct(s.J[k].transpose());
  }
  // M = sum_ab WA_a Q_ab WA_b^T: the pairs a < b once with their transposes (Q_ba = Q_ab^T).
  s.M.setZero(m, m);
  for (int a = 0; a < nk; ++a) {
    if (!s.pointers[a]) continue;
    const int na = static_cast<int>(s.J[a].rows());
    for (int b = a; b < nk; ++b) {
      if (!s.pointers[b]) continue;
      const int nb = static_cast<int>(s.J[b].rows());
      auto T = s.T.topLeftCorner(m, nb);
      const Covariance::StoredBlock stored = covariance.stored_cofactor(blocks[a], blocks[b]);
      if (!stored.data) {
        covariance.cofactor(blocks[a], blocks[b], s.Q);
        T.noalias() = s.WA[a].lazyProduct(s.Q);
      } else if (stored.transposed) {
        T.noalias() = s.WA[a].lazyProduct(
            ConstMap(stored.data, nb, na, Eigen::OuterStride<>(stored.stride)).transpose());
      } else {
        T.noalias() =
            s.WA[a].lazyProduct(ConstMap(stored.data, na, nb, Eigen::OuterStride<>(stored.stride)));
      }
      auto MT = s.MT.topLeftCorner(m, m);
      MT.noalias() = T.lazyProduct(s.WA[b].transpose());
      s.M += MT;
      if (b != a) s.M += MT.transpose();
    }
  }
}

// The tests of component k of an observation in the adjustment: w, tau,
// gross error, MDB and external reliability in their general forms, from
// (P v)_c, (P Q_vv P)_cc and P_cc.
void test_adjusted_component(std::int64_t k, double pv, double pqp, double p, double sigma0,
                             double delta0, Reliability& out) {
  if (!(pqp > 0)) {  // no redundancy: nothing to test
    out.w[k] = out.tau[k] = out.gross_error[k] = out.mdb[k] = out.external[k] = 0.0;
    return;
  }
  out.w[k] = pv / std::sqrt(pqp);
  out.tau[k] = sigma0 > 0 ? out.w[k] / sigma0 : 0.0;
  out.gross_error[k] = -pv / pqp;
  out.mdb[k] = delta0 / std::sqrt(pqp);
  out.external[k] = delta0 * std::sqrt(std::max(p / pqp - 1.0, 0.0));
}

// The tests of component k of a rejected observation, a prediction with
// residual v and sigma sigma_pred = sqrt(Q_ll + A Q_xx A^T)_cc: the estimates
// do not depend on it, so its whole residual is the estimated error (-v),
// w = v / sigma_pred, the MDB is delta0 sigma_pred and the external
// reliability 0.
void test_predicted_component(std::int64_t k, double v, double sigma_pred, double sigma0,
                              double delta0, Reliability& out) {
  if (!(sigma_pred > 0)) {
    out.w[k] = out.tau[k] = out.gross_error[k] = out.mdb[k] = out.external[k] = 0.0;
    return;
  }
  out.w[k] = v / sigma_pred;
  out.tau[k] = sigma0 > 0 ? out.w[k] / sigma0 : 0.0;
  out.gross_error[k] = -v;
  out.mdb[k] = delta0 * sigma_pred;
  out.external[k] = 0.0;
}

// The tests of observation i (m residual rows; M = m or Eigen::Dynamic)
// from s.M = W A Q_xx A^T W^T: R = I - M (I + M for a prediction, not part
// of the adjustment), Q_vv P = W^-1 R W, Q_vv = W^-1 R W^-T,
// P Q_vv P = W^T R W, and with e = W v the block test e^T R^-1 e.
template <int M>
void test_observation(const ObservationScratch& s, int m, bool active, ObservationId i,
                      double sigma0, double delta0, Reliability& out) {
  using Matrix = Eigen::Matrix<double, M, M>;
  using Vector = Eigen::Matrix<double, M, 1>;
  const Matrix W = s.W;
  Matrix R = active ? Matrix(-s.M) : Matrix(s.M);
  R.diagonal().array() += 1.0;
  const Matrix W_inverse = W.template triangularView<Eigen::Lower>().solve(Matrix::Identity(m, m));
  const Matrix WR = W_inverse * R;
  const Matrix QvvP = WR * W;
  const Matrix Qvv = WR * W_inverse.transpose();
  const Matrix PQvvP = W.transpose() * R * W;
  const Matrix P = W.transpose() * W;
  const Vector v = s.v;
  const Vector e = W * v;
  const Vector Pv = W.transpose() * e;
  out.weighted_square[i] = e.squaredNorm();
  out.block_test[i] = e.dot(R.ldlt().solve(e));
  for (int c = 0; c < m; ++c) {
    const auto k = out.first[i] + c;
    out.residual[k] = v[c];
    out.sigma_v[k] = std::sqrt(std::max(Qvv(c, c), 0.0));
    out.redundancy[k] = active ? QvvP(c, c) : 0.0;
    if (active)
      test_adjusted_component(k, Pv[c], PQvvP(c, c), P(c, c), sigma0, delta0, out);
    else
      test_predicted_component(k, v[c], out.sigma_v[k], sigma0, delta0, out);
  }
}

// Rejected observations are tested as predictions, which needs the cofactors
// of every pair of blocks they touch (checked here: the parallel loop below
// must not throw).
void require_prediction_cofactors(const Problem& problem, const Covariance& covariance) {
  for (ObservationId i = 0; i < problem.observation_count(); ++i) {
    if (problem.observation(i).active) continue;
    const auto blocks = problem.observation_blocks(i);
    for (const BlockId a : blocks)
      for (const BlockId b : blocks)
        if (!covariance.has_cofactor(a, b))
          throw CofactorsUnavailable("the rejected observation of " + problem.block_name(a) +
                                     " and " + problem.block_name(b) +
                                     " cannot be tested as a prediction (no cofactor block)");
  }
}

}  // namespace

Reliability compute_reliability(const Problem& problem, const Covariance& covariance, double sigma0,
                                const TestSettings& settings) {
  require_prediction_cofactors(problem, covariance);
  Reliability out;
  const auto n = problem.observation_count();
  out.first.resize(n);
  std::int64_t components = 0;
  for (ObservationId i = 0; i < n; ++i) {
    out.first[i] = components;
    components += problem.residual_size(i);
  }
  // Every entry is written below, on the threads that compute it: the
  // arrays (over 100 MB for a 2000-photo block) are first touched there.
  for (auto* v : {&out.residual, &out.sigma_v, &out.redundancy, &out.w, &out.tau, &out.gross_error,
                  &out.mdb, &out.external})
    v->resize(components);
  out.block_test.resize(n);
  out.weighted_square.resize(n);
  const double delta0 = settings.delta0();

  int max_rows = 1, max_block = 1;
  for (ObservationId i = 0; i < n; ++i) max_rows = std::max(max_rows, problem.residual_size(i));
  std::vector<char> has_fixed_component(problem.block_count(), 0);
  for (BlockId b = 0; b < problem.block_count(); ++b) {
    max_block = std::max(max_block, problem.block_size(b));
    for (int c = 0; c < problem.block_size(b); ++c)
      if (problem.state(b, c) == ComponentState::fixed) has_fixed_component[b] = 1;
  }

#pragma omp parallel
  {
    ObservationScratch s(max_rows, max_block);
#pragma omp for schedule(dynamic, 256)
    for (ObservationId i = 0; i < n; ++i) {
      const int m = problem.residual_size(i);
      const auto& record = problem.observation(i);
      observation_cofactors(problem, covariance, has_fixed_component, i, s);
      switch (m) {  // fixed-size algebra for the common residual sizes
        case 1:
          test_observation<1>(s, m, record.active, i, sigma0, delta0, out);
          break;
        case 2:
          test_observation<2>(s, m, record.active, i, sigma0, delta0, out);
          break;
        case 3:
          test_observation<3>(s, m, record.active, i, sigma0, delta0, out);
          break;
        default:
          test_observation<Eigen::Dynamic>(s, m, record.active, i, sigma0, delta0, out);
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
