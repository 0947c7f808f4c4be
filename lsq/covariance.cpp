// Selected inverse of the reduced system plus point back-substitution; see covariance.hpp.
#include "lsq/covariance.hpp"

#include "lsq/adjustment.hpp"
#include "lsq/linearized_system.hpp"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>

namespace alidade::lsq {

struct Covariance::Impl {
  const Problem* problem = nullptr;
  std::vector<int> reduced_index;  // block -> reduced index or -1
  std::vector<int> reduced_start;  // reduced index -> first scalar
  std::unique_ptr<SelectedInverse> inverse;
  // Eliminated points: Q_pp and Q_pr for every reduced block r coupled to p.
  std::vector<int> point_index;  // block -> point index or -1
  std::vector<Eigen::Matrix3d> Q_pp;
  std::vector<std::unordered_map<int, Eigen::MatrixXd>> Q_pr;

  Eigen::MatrixXd reduced_block(int ra, int rb) const {
    const int na = sizes[ra], nb = sizes[rb];
    Eigen::MatrixXd Q(na, nb);
    for (int i = 0; i < na; ++i)
      for (int j = 0; j < nb; ++j)
        Q(i, j) = (*inverse)(reduced_start[ra] + i, reduced_start[rb] + j);
    return Q;
  }
  std::vector<int> sizes;  // reduced index -> block size
};

namespace {

std::unique_ptr<Covariance::Impl> make_impl(const Problem& problem, LinearizedSystem& system) {
  auto impl = std::make_unique<Covariance::Impl>();
  impl->problem = &problem;
  NormalEquations& ne = system.equations;
  if (!ne.assemble(problem, 0.0))
    throw std::runtime_error("covariance: an observation model is undefined at the estimates");
  if (!ne.undetermined_points().empty() || !system.solver->factorize(ne.reduced_matrix()))
    throw std::runtime_error("covariance: the normal equations are singular at the estimates");
  impl->inverse = system.solver->selected_inverse();
  const auto& S = ne.reduced_matrix();
  impl->reduced_index.assign(problem.block_count(), -1);
  impl->point_index.assign(problem.block_count(), -1);
  for (int r = 0; r < ne.reduced_block_count(); ++r) {
    impl->reduced_index[ne.reduced_block(r)] = r;
    impl->reduced_start.push_back(S.block_start(r));
    impl->sizes.push_back(S.block_size(r));
  }
  const int np = ne.point_count();
  impl->Q_pp.resize(np);
  impl->Q_pr.resize(np);
#pragma omp parallel for schedule(dynamic, 64)
  for (int p = 0; p < np; ++p) {
    PointSystem ps = ne.point_system(problem, p, 0.0);
    // Reduced blocks seen only through rejected (inactive) observations of
    // the point have no coupling (E = 0) but still a cofactor with it, which
    // the test of the rejected observation as a prediction needs.
    for (ObservationId i : ne.point_observations(p))
      for (BlockId b : problem.observation_blocks(i)) {
        const int r = ne.reduced_index(b);
        if (r < 0 || std::find(ps.reduced.begin(), ps.reduced.end(), r) != ps.reduced.end())
          continue;
        ps.reduced.push_back(r);
        ps.E.push_back(Eigen::MatrixXd::Zero(problem.block_size(b), 3));
      }
    const int nr = static_cast<int>(ps.reduced.size());
    // G_a = sum_b Q_ab E_b  (n_a x 3), so that E^T Q E = sum_a E_a^T G_a.
    std::vector<Eigen::MatrixXd> G(nr);
    for (int a = 0; a < nr; ++a) {
      G[a] = Eigen::MatrixXd::Zero(ps.E[a].rows(), 3);
      for (int b = 0; b < nr; ++b)
        G[a].noalias() += impl->reduced_block(ps.reduced[a], ps.reduced[b]) * ps.E[b];
    }
    Eigen::Matrix3d EtQE = Eigen::Matrix3d::Zero();
    for (int a = 0; a < nr; ++a) EtQE.noalias() += ps.E[a].transpose() * G[a];
    impl->Q_pp[p] = ps.C_inverse + ps.C_inverse * EtQE * ps.C_inverse;
    for (int a = 0; a < nr; ++a) impl->Q_pr[p][ps.reduced[a]] = -ps.C_inverse * G[a].transpose();
  }
  for (int p = 0; p < np; ++p) impl->point_index[ne.point_block(p)] = p;
  return impl;
}

}  // namespace

Covariance::Covariance(const Problem& problem, const SolverOptions& options) {
  auto system = make_linearized_system(problem, options);
  impl_ = make_impl(problem, *system);
}

Covariance::Covariance(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Covariance::~Covariance() = default;
Covariance::Covariance(Covariance&&) noexcept = default;
Covariance& Covariance::operator=(Covariance&&) noexcept = default;

bool Covariance::has_cofactor(BlockId a, BlockId b) const {
  const Impl& d = *impl_;
  const int ra = d.reduced_index[a], rb = d.reduced_index[b];
  const int pa = d.point_index[a], pb = d.point_index[b];
  if ((ra < 0 && pa < 0) || (rb < 0 && pb < 0)) return true;  // a fixed block: zeros
  if (ra >= 0 && rb >= 0) return d.inverse->contains(d.reduced_start[ra], d.reduced_start[rb]);
  if (pa >= 0 && pb >= 0) return a == b;
  if (pa >= 0) return d.Q_pr[pa].count(rb) > 0;
  return d.Q_pr[pb].count(ra) > 0;
}

Eigen::MatrixXd Covariance::cofactor(BlockId a, BlockId b) const {
  const Impl& d = *impl_;
  const Problem& problem = *d.problem;
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(problem.block_size(a), problem.block_size(b));
  if (!has_cofactor(a, b))
    throw std::out_of_range("cofactor: blocks " + problem.block_name(a) + " and " +
                            problem.block_name(b) + " share no observation");
  const int ra = d.reduced_index[a], rb = d.reduced_index[b];
  const int pa = d.point_index[a], pb = d.point_index[b];
  if ((ra < 0 && pa < 0) || (rb < 0 && pb < 0)) return Q;
  if (ra >= 0 && rb >= 0)
    Q = d.reduced_block(ra, rb);
  else if (pa >= 0 && pb >= 0)
    Q = d.Q_pp[pa];
  else if (pa >= 0)
    Q = d.Q_pr[pa].at(rb);
  else
    Q = d.Q_pr[pb].at(ra).transpose();
  // Fixed components inside free blocks carry an identity row; their cofactor is 0.
  for (int i = 0; i < Q.rows(); ++i)
    if (problem.state(a, i) == ComponentState::fixed) Q.row(i).setZero();
  for (int j = 0; j < Q.cols(); ++j)
    if (problem.state(b, j) == ComponentState::fixed) Q.col(j).setZero();
  return Q;
}

Covariance Adjustment::covariance() const {
  return Covariance(make_impl(problem_, *system_));
}

}  // namespace alidade::lsq
