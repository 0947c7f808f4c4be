// Normal-equation assembly with the Schur complement; see normal_equations.hpp.
#include "lsq/normal_equations.hpp"

#include <omp.h>
#include <Eigen/Cholesky>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace alidade::lsq {
// Marquardt damping adds lambda * max(N_ii, floor): the floor keeps a
// parameter whose column has vanished (an exponent driven to underflow, say)
// from escaping the damping, as in Ceres' LM diagonal.
double NormalEquations::damping_weight(double diagonal) {
  return std::max(diagonal, 1e-6);
}

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMajorMap = Eigen::Map<RowMajorMatrix>;

// Per-thread buffers for one observation's residual and Jacobians.
struct NormalEquations::Scratch {
  Scratch(int max_residual, int max_block, int max_blocks)
      : residual(max_residual),
        whitened(max_residual),
        raw(static_cast<size_t>(max_blocks) * max_residual * max_block),
        weighted(static_cast<size_t>(max_blocks) * max_residual * max_block),
        raw_pointer(max_blocks),
        stride(static_cast<size_t>(max_residual) * max_block) {}
  std::vector<double> residual, whitened, raw, weighted;
  std::vector<double*> raw_pointer;
  size_t stride;
  double* weighted_jacobian(int k) { return weighted.data() + k * stride; }
};

NormalEquations::NormalEquations(const Problem& problem, bool eliminate_points, int threads)
    : threads_(threads > 0 ? threads : omp_get_max_threads()), S_({}, {}) {
  const int nb = problem.block_count();
  reduced_index_.assign(nb, -1);
  point_index_.assign(nb, -1);
  for (BlockId b = 0; b < nb; ++b) {
    if (problem.is_block_fixed(b)) continue;
    if (eliminate_points && problem.is_eliminated(b)) {
      point_index_[b] = static_cast<int>(points_.size());
      points_.push_back(b);
    } else {
      reduced_index_[b] = static_cast<int>(reduced_blocks_.size());
      reduced_blocks_.push_back(b);
    }
    max_block_ = std::max(max_block_, problem.block_size(b));
  }
  for (ModelId m = 0; m < problem.model_count(); ++m) {
    max_residual_ = std::max(max_residual_, problem.model(m).residual_size());
    max_blocks_per_obs_ =
        std::max(max_blocks_per_obs_, static_cast<int>(problem.model(m).block_sizes().size()));
    for (int size : problem.model(m).block_sizes()) max_block_ = std::max(max_block_, size);
  }

  // Observations per point (CSR) and the direct ones.
  const auto n_obs = problem.observation_count();
  std::vector<int> obs_point(n_obs, -1);
  point_obs_begin_.assign(points_.size() + 1, 0);
  for (ObservationId i = 0; i < n_obs; ++i) {
    for (BlockId b : problem.observation_blocks(i))
      if (point_index_[b] >= 0) obs_point[i] = point_index_[b];
    if (obs_point[i] >= 0)
      ++point_obs_begin_[obs_point[i] + 1];
    else
      direct_obs_.push_back(i);
  }
  for (size_t p = 0; p < points_.size(); ++p) point_obs_begin_[p + 1] += point_obs_begin_[p];
  point_obs_.resize(point_obs_begin_.back());
  {
    std::vector<std::int64_t> fill(point_obs_begin_.begin(), point_obs_begin_.end() - 1);
    for (ObservationId i = 0; i < n_obs; ++i)
      if (obs_point[i] >= 0) point_obs_[fill[obs_point[i]]++] = i;
  }

  // Block pattern of S: pairs within a direct observation, and pairs of
  // reduced blocks that see the same point.
  std::vector<std::vector<int>> upper(reduced_blocks_.size());
  std::vector<int> touched;
  auto add_pairs = [&](std::vector<int>& set) {
    std::sort(set.begin(), set.end());
    set.erase(std::unique(set.begin(), set.end()), set.end());
    for (size_t a = 0; a < set.size(); ++a)
      for (size_t c = a + 1; c < set.size(); ++c) upper[set[c]].push_back(set[a]);
  };
  for (ObservationId i : direct_obs_) {
    touched.clear();
    for (BlockId b : problem.observation_blocks(i))
      if (reduced_index_[b] >= 0) touched.push_back(reduced_index_[b]);
    add_pairs(touched);
  }
  for (size_t p = 0; p < points_.size(); ++p) {
    touched.clear();
    for (auto k = point_obs_begin_[p]; k < point_obs_begin_[p + 1]; ++k)
      for (BlockId b : problem.observation_blocks(point_obs_[k]))
        if (reduced_index_[b] >= 0) touched.push_back(reduced_index_[b]);
    add_pairs(touched);
  }
  std::vector<int> sizes(reduced_blocks_.size());
  for (size_t r = 0; r < reduced_blocks_.size(); ++r)
    sizes[r] = problem.block_size(reduced_blocks_[r]);
  S_ = BlockSparseMatrix(std::move(sizes), std::move(upper));
  rhs_ = Eigen::VectorXd::Zero(S_.scalar_size());
  diagonal_ = Eigen::VectorXd::Ones(problem.parameter_count());
  point_cache_.resize(points_.size());
}

std::vector<bool> NormalEquations::global_blocks() const {
  const int nb = S_.block_count();
  std::vector<int> degree(nb, 0);
  for (int c = 0; c < nb; ++c)
    for (int r : S_.column_blocks(c))
      if (r != c) ++degree[r], ++degree[c];
  std::vector<int> sorted = degree;
  std::nth_element(sorted.begin(), sorted.begin() + nb / 2, sorted.end());
  const int median = nb > 0 ? sorted[nb / 2] : 0;
  // A block coupled to far more blocks than is typical (calibration, lever
  // arm, boresight, block-wide drift) is ordered last to limit fill-in.
  const int threshold = std::max(32, 4 * median);
  std::vector<bool> global(nb);
  for (int b = 0; b < nb; ++b) global[b] = degree[b] > threshold;
  return global;
}

template <class DirectFn>
bool NormalEquations::linearize_observation(const Problem& problem, ObservationId i, Scratch& s,
                                            DirectFn&& direct) const {
  const ObservationRecord& record = problem.observation(i);
  if (!record.active) return true;
  const auto blocks = problem.observation_blocks(i);
  const int m = problem.residual_size(i);
  const int nk = static_cast<int>(blocks.size());
  for (int k = 0; k < nk; ++k)
    s.raw_pointer[k] = problem.is_block_fixed(blocks[k]) ? nullptr : s.raw.data() + k * s.stride;
  if (!problem.evaluate(i, s.residual.data(), s.raw_pointer.data())) return false;
  const double scale = 1.0 / std::sqrt(problem.variance_factor(record.group));
  const auto W = problem.whitening(i);
  Eigen::Map<Eigen::VectorXd> e(s.whitened.data(), m);
  e.noalias() = scale * W * Eigen::Map<const Eigen::VectorXd>(s.residual.data(), m);
  for (int k = 0; k < nk; ++k) {
    if (s.raw_pointer[k] == nullptr) continue;
    const int n = problem.block_size(blocks[k]);
    RowMajorMap A(s.weighted_jacobian(k), m, n);
    A.noalias() = scale * W * RowMajorMap(s.raw_pointer[k], m, n);
    for (int c = 0; c < n; ++c)
      if (problem.state(blocks[k], c) == ComponentState::fixed) A.col(c).setZero();
  }
  direct(blocks, m, e);
  return true;
}

// One observation's direct terms: A_a^T A_c into S for every pair of its
// reduced blocks (a <= c; a block listed twice gets both orders), -A_a^T e
// into the right-hand side and the column norms into the undamped diagonal.
void NormalEquations::add_to_reduced(const Problem& problem, std::span<const BlockId> blocks, int m,
                                     const Eigen::Map<Eigen::VectorXd>& e, Scratch& s,
                                     double* S_values, double* rhs, double* reduced_diag) const {
  const int nk = static_cast<int>(blocks.size());
  for (int a = 0; a < nk; ++a) {
    const int ra = reduced_index_[blocks[a]];
    if (ra < 0) continue;
    RowMajorMap Aa(s.weighted_jacobian(a), m, problem.block_size(blocks[a]));
    Eigen::Map<Eigen::VectorXd>(rhs + S_.block_start(ra), Aa.cols()).noalias() -=
        Aa.transpose() * e;
    Eigen::Map<Eigen::VectorXd>(reduced_diag + S_.block_start(ra), Aa.cols()) +=
        Aa.colwise().squaredNorm().transpose();
    for (int c = 0; c < nk; ++c) {
      const int rc = reduced_index_[blocks[c]];
      if (rc < ra) continue;
      RowMajorMap Ac(s.weighted_jacobian(c), m, problem.block_size(blocks[c]));
      S_.block(S_values, ra, rc).noalias() += Aa.transpose().lazyProduct(Ac);
    }
  }
}

bool NormalEquations::linearize_point(const Problem& problem, int p, double lambda, Scratch& s,
                                      PointSystem& out, double* S_values, double* rhs,
                                      double* reduced_diag) const {
  out.C.setZero();
  out.b.setZero();
  out.reduced.clear();  // E keeps its matrices: they are reset when reused
  std::size_t used = 0;
  const BlockId point = points_[p];
  bool ok = true;
  for (auto k = point_obs_begin_[p]; k < point_obs_begin_[p + 1] && ok; ++k) {
    ok = linearize_observation(
        problem, point_obs_[k], s,
        [&](std::span<const BlockId> blocks, int m, const Eigen::Map<Eigen::VectorXd>& e) {
          const int nk = static_cast<int>(blocks.size());
          int slot_p = -1;
          for (int a = 0; a < nk; ++a)
            if (blocks[a] == point) slot_p = a;
          RowMajorMap Ap(s.weighted_jacobian(slot_p), m, 3);
          out.C.noalias() += Ap.transpose().lazyProduct(Ap);
          out.b.noalias() -= Ap.transpose() * e;
          for (int a = 0; a < nk; ++a) {
            const int ra = reduced_index_[blocks[a]];
            if (ra < 0) continue;
            RowMajorMap Aa(s.weighted_jacobian(a), m, problem.block_size(blocks[a]));
            auto it = std::find(out.reduced.begin(), out.reduced.end(), ra);
            if (it == out.reduced.end()) {
              out.reduced.push_back(ra);
              if (out.E.size() <= used) out.E.emplace_back();
              out.E[used++].setZero(Aa.cols(), 3);
              it = out.reduced.end() - 1;
            }
            out.E[it - out.reduced.begin()].noalias() += Aa.transpose().lazyProduct(Ap);
          }
          if (S_values != nullptr)
            add_to_reduced(problem, blocks, m, e, s, S_values, rhs, reduced_diag);
        });
  }
  if (!ok) return false;
  out.E.resize(used);

  // Priors and fixed components of the point itself.
  const auto x = problem.values(point);
  for (int c = 0; c < 3; ++c) {
    switch (problem.state(point, c)) {
      case ComponentState::weighted: {
        const double w = 1.0 / (problem.prior_sigma(point, c) * problem.prior_sigma(point, c));
        out.C(c, c) += w;
        out.b(c) -= w * (x[c] - problem.prior_value(point, c));
        break;
      }
      case ComponentState::fixed:
        out.C.row(c).setZero();
        out.C.col(c).setZero();
        out.C(c, c) = 1.0;
        out.b(c) = 0.0;
        break;
      case ComponentState::free:
        break;
    }
  }
  // Equilibrated pivots of the undamped C: a tiny one means an undetermined point.
  {
    const Eigen::Vector3d d = out.C.diagonal();
    double min_pivot = 1.0;
    if ((d.array() > 0).all()) {
      const Eigen::Vector3d inv_sqrt = d.cwiseSqrt().cwiseInverse();
      const Eigen::Matrix3d Ce = inv_sqrt.asDiagonal() * out.C * inv_sqrt.asDiagonal();
      Eigen::LDLT<Eigen::Matrix3d> ldlt(Ce);
      min_pivot = ldlt.vectorD().minCoeff();
    } else {
      min_pivot = 0.0;
    }
    out.min_equilibrated_pivot = min_pivot;
  }
  out.undamped_diagonal = out.C.diagonal();
  for (int c = 0; c < 3; ++c) {
    if (problem.state(point, c) == ComponentState::fixed) continue;
    out.C(c, c) += lambda * damping_weight(out.C(c, c));
  }
  Eigen::LLT<Eigen::Matrix3d> llt(out.C);
  if (llt.info() != Eigen::Success || out.min_equilibrated_pivot < rank_tolerance)
    out.C_inverse.setZero();
  else
    out.C_inverse = llt.solve(Eigen::Matrix3d::Identity());
  if (S_values == nullptr) return true;

  // Schur complement contributions.
  const int nr = static_cast<int>(out.reduced.size());
  for (int a = 0; a < nr; ++a) {
    const Eigen::Matrix<double, Eigen::Dynamic, 3> F = out.E[a].lazyProduct(out.C_inverse);
    const int ra = out.reduced[a];
    Eigen::Map<Eigen::VectorXd>(rhs + S_.block_start(ra), F.rows()).noalias() -= F * out.b;
    for (int c = 0; c < nr; ++c) {
      const int rc = out.reduced[c];
      if (rc < ra) continue;
      S_.block(S_values, ra, rc).noalias() -= F.lazyProduct(out.E[c].transpose());
    }
  }
  return true;
}

bool NormalEquations::assemble(const Problem& problem, double lambda) {
  S_.set_zero();
  rhs_.setZero();
  const int n_scalar = S_.scalar_size();
  const std::int64_t nnz = S_.nonzero_count();
  Eigen::VectorXd reduced_diag = Eigen::VectorXd::Zero(n_scalar);
  std::atomic<bool> ok{true};
  std::vector<std::vector<int>> undetermined(threads_);
  std::vector<std::vector<double>> S_buffers(threads_ - 1), rhs_buffers(threads_ - 1),
      diag_buffers(threads_ - 1);

#pragma omp parallel num_threads(threads_)
  {
    const int t = omp_get_thread_num();
    double* S_values = S_.values().data();
    double* rhs = rhs_.data();
    double* diag = reduced_diag.data();
    if (t > 0) {
      S_buffers[t - 1].assign(nnz, 0.0);
      rhs_buffers[t - 1].assign(n_scalar, 0.0);
      diag_buffers[t - 1].assign(n_scalar, 0.0);
      S_values = S_buffers[t - 1].data();
      rhs = rhs_buffers[t - 1].data();
      diag = diag_buffers[t - 1].data();
    }
    Scratch s(max_residual_, max_block_, max_blocks_per_obs_);

#pragma omp for schedule(static) nowait
    for (std::int64_t k = 0; k < static_cast<std::int64_t>(direct_obs_.size()); ++k) {
      const bool good = linearize_observation(
          problem, direct_obs_[k], s,
          [&](std::span<const BlockId> blocks, int m, const Eigen::Map<Eigen::VectorXd>& e) {
            add_to_reduced(problem, blocks, m, e, s, S_values, rhs, diag);
          });
      if (!good) ok = false;
    }

#pragma omp for schedule(static)
    for (int p = 0; p < static_cast<int>(points_.size()); ++p) {
      PointSystem& system = point_cache_[p];
      if (!linearize_point(problem, p, lambda, s, system, S_values, rhs, diag)) {
        ok = false;
        continue;
      }
      if (system.min_equilibrated_pivot < rank_tolerance) undetermined[t].push_back(p);
      const auto offset = problem.offset(points_[p]);
      for (int c = 0; c < 3; ++c)
        diagonal_[offset + c] = problem.state(points_[p], c) == ComponentState::fixed
                                    ? 1.0
                                    : system.undamped_diagonal[c];
    }

    // Sum the per-thread buffers into the shared matrix.
#pragma omp for schedule(static)
    for (std::int64_t k = 0; k < nnz; ++k)
      for (auto& buffer : S_buffers) S_.values()[k] += buffer[k];
#pragma omp for schedule(static)
    for (int k = 0; k < n_scalar; ++k)
      for (int b = 0; b < threads_ - 1; ++b) {
        rhs_[k] += rhs_buffers[b][k];
        reduced_diag[k] += diag_buffers[b][k];
      }
  }

  undetermined_points_.clear();
  for (auto& list : undetermined)
    undetermined_points_.insert(undetermined_points_.end(), list.begin(), list.end());
  std::sort(undetermined_points_.begin(), undetermined_points_.end());

  // Reduced blocks: priors, fixed components, undamped diagonal, damping.
  for (int r = 0; r < S_.block_count(); ++r) {
    const BlockId b = reduced_blocks_[r];
    const auto x = problem.values(b);
    auto D = S_.block(r, r);
    const int start = S_.block_start(r);
    for (int c = 0; c < problem.block_size(b); ++c) {
      double& d = reduced_diag[start + c];
      switch (problem.state(b, c)) {
        case ComponentState::weighted: {
          const double w = 1.0 / (problem.prior_sigma(b, c) * problem.prior_sigma(b, c));
          D(c, c) += w;
          rhs_[start + c] -= w * (x[c] - problem.prior_value(b, c));
          d += w;
          break;
        }
        case ComponentState::fixed:
          D(c, c) = 1.0;
          rhs_[start + c] = 0.0;
          d = 1.0;
          break;
        case ComponentState::free:
          break;
      }
      if (problem.state(b, c) != ComponentState::fixed) D(c, c) += lambda * damping_weight(d);
      diagonal_[problem.offset(b) + c] = d;
    }
  }
  return ok;
}

Eigen::VectorXd NormalEquations::back_substitute(const Problem& problem,
                                                 const Eigen::VectorXd& dx_reduced,
                                                 double* dx_dot_b) const {
  Eigen::VectorXd dx = Eigen::VectorXd::Zero(problem.parameter_count());
  for (int r = 0; r < S_.block_count(); ++r) {
    const BlockId b = reduced_blocks_[r];
    dx.segment(problem.offset(b), problem.block_size(b)) =
        dx_reduced.segment(S_.block_start(r), problem.block_size(b));
  }
  // dx^T b = dx_r^T s + sum_p [(E_p^T dx_r)^T C_p^-1 b_p + dx_p^T b_p], with s the reduced rhs.
  double product = dx_reduced.dot(rhs_);
#pragma omp parallel for num_threads(threads_) reduction(+ : product) schedule(static)
  for (int p = 0; p < static_cast<int>(points_.size()); ++p) {
    {
      const PointSystem& system = point_cache_[p];
      Eigen::Vector3d coupling = Eigen::Vector3d::Zero();  // E_p^T dx_r
      for (size_t a = 0; a < system.reduced.size(); ++a) {
        const int ra = system.reduced[a];
        coupling.noalias() +=
            system.E[a].transpose() * dx_reduced.segment(S_.block_start(ra), system.E[a].rows());
      }
      const Eigen::Vector3d dx_p = system.C_inverse * (system.b - coupling);
      dx.segment<3>(problem.offset(points_[p])) = dx_p;
      product += coupling.dot(system.C_inverse * system.b) + dx_p.dot(system.b);
    }
  }
  if (dx_dot_b) *dx_dot_b = product;
  return dx;
}

PointSystem NormalEquations::point_system(const Problem& problem, int p, double lambda) const {
  Scratch s(max_residual_, max_block_, max_blocks_per_obs_);
  PointSystem system;
  linearize_point(problem, p, lambda, s, system, nullptr, nullptr, nullptr);
  return system;
}

}  // namespace alidade::lsq
