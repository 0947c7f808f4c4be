// Normal-equation assembly with the Schur complement; see normal_equations.hpp.
#include "alidade/lsq/detail/normal_equations.hpp"

#include "alidade/base/huge_pages.hpp"
#include "alidade/lsq/detail/block_size_dispatch.hpp"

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

namespace {

// An n x 3 coupling block E_a or E_a C^-1, column-major.
template <int N>
using CouplingMap = Eigen::Map<Eigen::Matrix<double, N, 3>>;
template <int N>
using ConstCouplingMap = Eigen::Map<const Eigen::Matrix<double, N, 3>>;

int pair_index(int a, int c) {
  return c * (c + 1) / 2 + a;
}  // a <= c

}  // namespace

// Per-thread state of one assembly.
struct NormalEquations::Scratch {
  // The thread's reduced system: S's values, the right-hand side, the diagonal.
  double* S = nullptr;
  double* rhs = nullptr;
  double* diag = nullptr;
  NormalTermTargets targets;  // the current observation's destinations in them
  std::vector<double> F;      // E_a C^-1 of the current point, slot after slot
};

NormalEquations::NormalEquations(const Problem& problem, bool eliminate_points, int threads)
    : threads_(threads > 0 ? threads : omp_get_max_threads()), S_({}, {}) {
  classify_blocks(problem, eliminate_points);
  group_observations_by_point(problem);
  std::vector<std::vector<int>> upper = lay_out_slots(problem);
  std::vector<int> sizes(reduced_blocks_.size());
  for (size_t r = 0; r < reduced_blocks_.size(); ++r)
    sizes[r] = problem.block_size(reduced_blocks_[r]);
  S_ = BlockSparseMatrix(std::move(sizes), std::move(upper));
  rhs_ = Eigen::VectorXd::Zero(S_.scalar_size());
  diagonal_ = Eigen::VectorXd::Ones(problem.parameter_count());
  locate_in_reduced_matrix(problem);
  E_values_.resize(static_cast<std::size_t>(E_begin_.back()));  // written by each assembly
  point_cache_.resize(points_.size());
  S_buffers_.resize(threads_ - 1);
  rhs_buffers_.resize(threads_ - 1);
  diag_buffers_.resize(threads_ - 1);
}

// Fixed components, and each non-fixed block either eliminated or reduced.
void NormalEquations::classify_blocks(const Problem& problem, bool eliminate_points) {
  const int nb = problem.block_count();
  reduced_index_.assign(nb, -1);
  point_index_.assign(nb, -1);
  fixed_.assign(problem.parameter_count(), 0);
  block_has_fixed_.assign(nb, 0);
  for (BlockId b = 0; b < nb; ++b) {
    for (int c = 0; c < problem.block_size(b); ++c)
      if (problem.state(b, c) == ComponentState::fixed) {
        fixed_[problem.offset(b) + c] = 1;
        block_has_fixed_[b] = 1;
      }
    if (problem.is_block_fixed(b)) continue;
    if (eliminate_points && problem.is_eliminated(b)) {
      point_index_[b] = static_cast<int>(points_.size());
      points_.push_back(b);
    } else {
      reduced_index_[b] = static_cast<int>(reduced_blocks_.size());
      reduced_blocks_.push_back(b);
    }
  }
}

// Observations per point (CSR) and the direct ones.
void NormalEquations::group_observations_by_point(const Problem& problem) {
  const auto n_obs = problem.observation_count();
  base::LargeVector<int> obs_point(n_obs, -1);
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
  base::LargeVector<std::int64_t> fill(point_obs_begin_.begin(), point_obs_begin_.end() - 1);
  for (ObservationId i = 0; i < n_obs; ++i)
    if (obs_point[i] >= 0) point_obs_[fill[obs_point[i]]++] = i;
}

// Slots of each point: the reduced blocks its observations touch, sorted.
// Returns the pattern of S above the diagonal: per reduced block c, the
// blocks a < c coupled to it through a point or a direct observation.
std::vector<std::vector<int>> NormalEquations::lay_out_slots(const Problem& problem) {
  std::vector<std::vector<int>> upper(reduced_blocks_.size());
  std::vector<int> touched;
  auto unique_sorted = [](std::vector<int>& set) {
    std::sort(set.begin(), set.end());
    set.erase(std::unique(set.begin(), set.end()), set.end());
  };
  auto add_pairs = [&](const std::vector<int>& set) {
    for (size_t a = 0; a < set.size(); ++a)
      for (size_t c = a + 1; c < set.size(); ++c) upper[set[c]].push_back(set[a]);
  };
  slot_begin_.assign(points_.size() + 1, 0);
  E_begin_.assign(points_.size() + 1, 0);
  for (size_t p = 0; p < points_.size(); ++p) {
    touched.clear();
    for (auto k = point_obs_begin_[p]; k < point_obs_begin_[p + 1]; ++k)
      for (BlockId b : problem.observation_blocks(point_obs_[k]))
        if (reduced_index_[b] >= 0) touched.push_back(reduced_index_[b]);
    unique_sorted(touched);
    add_pairs(touched);
    int E_size = 0;
    for (int r : touched) {
      slots_.push_back({r, E_size});
      E_size += 3 * problem.block_size(reduced_blocks_[r]);
    }
    slot_begin_[p + 1] = static_cast<std::int64_t>(slots_.size());
    E_begin_[p + 1] = E_begin_[p] + E_size;
  }
  for (ObservationId i : direct_obs_) {
    touched.clear();
    for (BlockId b : problem.observation_blocks(i))
      if (reduced_index_[b] >= 0) touched.push_back(reduced_index_[b]);
    unique_sorted(touched);
    add_pairs(touched);
  }
  return upper;
}

// S positions of every point's slot pairs, and each observation's slots.
void NormalEquations::locate_in_reduced_matrix(const Problem& problem) {
  pair_begin_.assign(points_.size() + 1, 0);
  for (size_t p = 0; p < points_.size(); ++p) {
    const auto n = slot_begin_[p + 1] - slot_begin_[p];
    pair_begin_[p + 1] = pair_begin_[p] + n * (n + 1) / 2;
  }
  pair_offset_.resize(pair_begin_.back());
  const auto n_obs = problem.observation_count();
  const std::int64_t refs =
      n_obs == 0 ? 0
                 : problem.blocks_offset(n_obs - 1) +
                       static_cast<std::int64_t>(problem.observation_blocks(n_obs - 1).size());
  obs_slot_.assign(refs, -1);
  const auto point_count = static_cast<std::int64_t>(points_.size());
  if (threads_ > 1) {
#pragma omp parallel for num_threads(threads_) schedule(static)
    for (std::int64_t p = 0; p < point_count; ++p) locate_point(problem, p);
  } else {
    for (std::int64_t p = 0; p < point_count; ++p) locate_point(problem, p);
  }
}

// Point p's slot pairs in S and the slot of each of its observations' blocks.
void NormalEquations::locate_point(const Problem& problem, std::int64_t p) {
  const Slot* slots = slots_.data() + slot_begin_[p];
  const int n = static_cast<int>(slot_begin_[p + 1] - slot_begin_[p]);
  for (int c = 0; c < n; ++c)
    for (int a = 0; a <= c; ++a)
      pair_offset_[pair_begin_[p] + pair_index(a, c)] =
          static_cast<int>(S_.block_offset(slots[a].reduced, slots[c].reduced));
  for (auto k = point_obs_begin_[p]; k < point_obs_begin_[p + 1]; ++k) {
    const ObservationId i = point_obs_[k];
    const auto blocks = problem.observation_blocks(i);
    for (size_t j = 0; j < blocks.size(); ++j) {
      const int r = reduced_index_[blocks[j]];
      if (r < 0) continue;
      const Slot* slot = std::lower_bound(
          slots, slots + n, r, [](const Slot& s, int value) { return s.reduced < value; });
      obs_slot_[problem.blocks_offset(i) + j] = static_cast<int>(slot - slots);
    }
  }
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

// The parts of an observation's targets that do not depend on its point.
void NormalEquations::fill_targets(const Problem& problem, ObservationId i, Scratch& s) const {
  NormalTermTargets& t = s.targets;
  const ObservationRecord& record = problem.observation(i);
  const auto blocks = problem.observation_blocks(i);
  const auto data = problem.observation_data(i);
  t.data = data.data();
  t.W = problem.whitening(i).data();
  t.scale = 1.0 / std::sqrt(problem.variance_factor(record.group));
  t.point = -1;
  for (size_t k = 0; k < blocks.size(); ++k) {
    const BlockId b = blocks[k];
    t.values[k] = problem.values(b).data();
    const int r = reduced_index_[b];
    t.reduced[k] = r;
    t.fixed[k] = block_has_fixed_[b] ? fixed_.data() + problem.offset(b) : nullptr;
    if (r < 0) continue;
    t.rhs[k] = s.rhs + S_.block_start(r);
    t.diag[k] = s.diag + S_.block_start(r);
    t.S_stride[k] = S_.column_stride(r);
  }
}

bool NormalEquations::linearize_direct(const Problem& problem, ObservationId i, Scratch& s) const {
  if (!problem.observation(i).active) return true;
  fill_targets(problem, i, s);
  NormalTermTargets& t = s.targets;
  const int nk = static_cast<int>(problem.observation_blocks(i).size());
  constexpr int K = NormalTermTargets::K;
  for (int k = 0; k < nk; ++k)
    for (int l = k; l < nk; ++l)
      if (t.reduced[k] >= 0 && t.reduced[l] >= 0)
        t.S_block[k * K + l] = t.S_block[l * K + k] =
            s.S + S_.block_offset(std::min(t.reduced[k], t.reduced[l]),
                                  std::max(t.reduced[k], t.reduced[l]));
  return problem.model(problem.observation(i).model).add_normal_terms(t);
}

bool NormalEquations::linearize_point(const Problem& problem, int p, double lambda, Scratch& s,
                                      double* E, PointCache& cache,
                                      Eigen::Vector3d& undamped_diagonal, double& min_pivot) const {
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  cache.b.setZero();
  std::fill(E, E + (E_begin_[p + 1] - E_begin_[p]), 0.0);
  const BlockId point = points_[p];
  const Slot* slots = slots_.data() + slot_begin_[p];
  const int* pairs = pair_offset_.data() + pair_begin_[p];
  NormalTermTargets& t = s.targets;
  t.C = &C;
  t.b = &cache.b;
  constexpr int K = NormalTermTargets::K;
  for (auto k = point_obs_begin_[p]; k < point_obs_begin_[p + 1]; ++k) {
    const ObservationId i = point_obs_[k];
    const ObservationRecord& record = problem.observation(i);
    if (!record.active) continue;
    fill_targets(problem, i, s);
    const auto blocks = problem.observation_blocks(i);
    const int* slot_of = obs_slot_.data() + problem.blocks_offset(i);
    const int nk = static_cast<int>(blocks.size());
    for (int a = 0; a < nk; ++a) {
      if (blocks[a] == point) t.point = a;
      if (slot_of[a] < 0) continue;
      t.E[a] = E + slots[slot_of[a]].E_offset;
      for (int c = a; c < nk; ++c)
        if (slot_of[c] >= 0)
          t.S_block[a * K + c] = t.S_block[c * K + a] =
              s.S +
              pairs[pair_index(std::min(slot_of[a], slot_of[c]), std::max(slot_of[a], slot_of[c]))];
    }
    if (!problem.model(record.model).add_normal_terms(t)) return false;
  }

  // Priors and fixed components of the point itself.
  const auto x = problem.values(point);
  for (int c = 0; c < 3; ++c) {
    switch (problem.state(point, c)) {
      case ComponentState::weighted: {
        const double w = 1.0 / (problem.prior_sigma(point, c) * problem.prior_sigma(point, c));
        C(c, c) += w;
        cache.b(c) -= w * (x[c] - problem.prior_value(point, c));
        break;
      }
      case ComponentState::fixed:
        C.row(c).setZero();
        C.col(c).setZero();
        C(c, c) = 1.0;
        cache.b(c) = 0.0;
        break;
      case ComponentState::free:
        break;
    }
  }
  // Equilibrated pivots of the undamped C: a tiny one means an undetermined point.
  const Eigen::Vector3d d = C.diagonal();
  min_pivot = 0.0;
  if ((d.array() > 0).all()) {
    const Eigen::Vector3d inv_sqrt = d.cwiseSqrt().cwiseInverse();
    const Eigen::Matrix3d Ce = inv_sqrt.asDiagonal() * C * inv_sqrt.asDiagonal();
    min_pivot = Eigen::LDLT<Eigen::Matrix3d>(Ce).vectorD().minCoeff();
  }
  undamped_diagonal = d;
  for (int c = 0; c < 3; ++c)
    if (problem.state(point, c) != ComponentState::fixed) C(c, c) += lambda * damping_weight(d(c));
  Eigen::LLT<Eigen::Matrix3d> llt(C);
  if (llt.info() != Eigen::Success || min_pivot < rank_tolerance)
    cache.C_inverse.setZero();
  else
    cache.C_inverse = llt.solve(Eigen::Matrix3d::Identity());
  return true;
}

// S -= sum E_a C^-1 E_c^T and s -= E_a C^-1 b over the point's slot pairs
// (fixed-size loops for the products: see normal_terms.hpp).
void NormalEquations::subtract_schur(int p, const double* E, const PointCache& cache,
                                     Scratch& s) const {
  const Slot* slots = slots_.data() + slot_begin_[p];
  const int* pairs = pair_offset_.data() + pair_begin_[p];
  const int n = static_cast<int>(slot_begin_[p + 1] - slot_begin_[p]);
  const auto E_size = E_begin_[p + 1] - E_begin_[p];
  if (static_cast<std::int64_t>(s.F.size()) < E_size) s.F.resize(E_size);
  double* F = s.F.data();
  for (int a = 0; a < n; ++a) {
    const int ra = slots[a].reduced;
    const int na = S_.block_size(ra);
    with_size(na, [&](auto size_a) {
      constexpr int Na = decltype(size_a)::value;
      CouplingMap<Na> Fa(F + slots[a].E_offset, na, 3);
      Fa.noalias() =
          ConstCouplingMap<Na>(E + slots[a].E_offset, na, 3).lazyProduct(cache.C_inverse);
      Eigen::Map<Eigen::Matrix<double, Na, 1>>(s.rhs + S_.block_start(ra), na).noalias() -=
          Fa.lazyProduct(cache.b);
    });
  }
  for (int c = 0; c < n; ++c) {
    const int rc = slots[c].reduced;
    const int nc = S_.block_size(rc);
    const int stride = S_.column_stride(rc);
    const double* Ec = E + slots[c].E_offset;
    for (int a = 0; a <= c; ++a) {
      const int na = S_.block_size(slots[a].reduced);
      const double* Fa = F + slots[a].E_offset;
      double* target = s.S + pairs[pair_index(a, c)];
      with_size(na, [&](auto size_a) {
        with_size(nc, [&](auto size_c) {
          constexpr int Na = decltype(size_a)::value, Nc = decltype(size_c)::value;
          add_block_product<Na, Nc, 3, -1>(target, stride, Fa, na, Ec, nc, na, nc);
        });
      });
    }
  }
}

bool NormalEquations::assemble(const Problem& problem, double lambda) {
  S_.set_zero();
  rhs_.setZero();
  Eigen::VectorXd reduced_diag = Eigen::VectorXd::Zero(S_.scalar_size());
  const bool ok = add_observation_terms(problem, lambda, reduced_diag);
  add_reduced_diagonal_terms(problem, lambda, reduced_diag);
  return ok;
}

// Every observation's terms, and the Schur complement of every point, in
// parallel with one buffer per thread; the undamped diagonal of the reduced
// blocks' observations into `reduced_diag`.
bool NormalEquations::add_observation_terms(const Problem& problem, double lambda,
                                            Eigen::VectorXd& reduced_diag) {
  std::atomic<bool> ok{true};
  std::vector<std::vector<int>> undetermined(threads_);
  if (threads_ > 1) {
    add_terms_in_parallel(problem, lambda, reduced_diag, ok, undetermined);
  } else {
    Scratch s;
    s.S = S_.values().data();
    s.rhs = rhs_.data();
    s.diag = reduced_diag.data();
    for (const ObservationId i : direct_obs_)
      if (!linearize_direct(problem, i, s)) ok = false;
    for (int p = 0; p < static_cast<int>(points_.size()); ++p)
      if (!add_point_terms(problem, p, lambda, s, undetermined[0])) ok = false;
  }
  undetermined_points_.clear();
  for (auto& list : undetermined)
    undetermined_points_.insert(undetermined_points_.end(), list.begin(), list.end());
  std::sort(undetermined_points_.begin(), undetermined_points_.end());
  return ok;
}

// The threads' share of the observations and points, each thread but the
// first into its own buffers, which are then summed into the shared ones.
void NormalEquations::add_terms_in_parallel(const Problem& problem, double lambda,
                                            Eigen::VectorXd& reduced_diag, std::atomic<bool>& ok,
                                            std::vector<std::vector<int>>& undetermined) {
  const int n_scalar = S_.scalar_size();
  const std::int64_t nnz = S_.nonzero_count();
#pragma omp parallel num_threads(threads_)
  {
    const int t = omp_get_thread_num();
    Scratch s;
    s.S = S_.values().data();
    s.rhs = rhs_.data();
    s.diag = reduced_diag.data();
    if (t > 0) {
      S_buffers_[t - 1].assign(nnz, 0.0);
      rhs_buffers_[t - 1].assign(n_scalar, 0.0);
      diag_buffers_[t - 1].assign(n_scalar, 0.0);
      s.S = S_buffers_[t - 1].data();
      s.rhs = rhs_buffers_[t - 1].data();
      s.diag = diag_buffers_[t - 1].data();
    }

#pragma omp for schedule(static) nowait
    for (std::int64_t k = 0; k < static_cast<std::int64_t>(direct_obs_.size()); ++k)
      if (!linearize_direct(problem, direct_obs_[k], s)) ok = false;

#pragma omp for schedule(static)
    for (int p = 0; p < static_cast<int>(points_.size()); ++p)
      if (!add_point_terms(problem, p, lambda, s, undetermined[t])) ok = false;

        // Sum the per-thread buffers into the shared matrix.
#pragma omp for schedule(static)
    for (std::int64_t k = 0; k < nnz; ++k)
      for (auto& buffer : S_buffers_) S_.values()[k] += buffer[k];
#pragma omp for schedule(static)
    for (int k = 0; k < n_scalar; ++k)
      for (int b = 0; b < threads_ - 1; ++b) {
        rhs_[k] += rhs_buffers_[b][k];
        reduced_diag[k] += diag_buffers_[b][k];
      }
  }
}

// Point p's normal terms and its Schur complement into the targets of `s`;
// false where a model is undefined. An undetermined point is appended to
// `undetermined`.
bool NormalEquations::add_point_terms(const Problem& problem, int p, double lambda, Scratch& s,
                                      std::vector<int>& undetermined) {
  double* E = E_values_.data() + E_begin_[p];
  Eigen::Vector3d undamped_diagonal;
  double min_pivot = 1.0;
  if (!linearize_point(problem, p, lambda, s, E, point_cache_[p], undamped_diagonal, min_pivot))
    return false;
  subtract_schur(p, E, point_cache_[p], s);
  if (min_pivot < rank_tolerance) undetermined.push_back(p);
  const auto offset = problem.offset(points_[p]);
  for (int c = 0; c < 3; ++c)
    diagonal_[offset + c] = fixed_[offset + c] ? 1.0 : undamped_diagonal[c];
  return true;
}

// Reduced blocks: priors, fixed components, undamped diagonal, damping.
void NormalEquations::add_reduced_diagonal_terms(const Problem& problem, double lambda,
                                                 Eigen::VectorXd& reduced_diag) {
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
  const int point_count = static_cast<int>(points_.size());
  if (threads_ > 1) {
#pragma omp parallel for num_threads(threads_) reduction(+ : product) schedule(static)
    for (int p = 0; p < point_count; ++p) product += substitute_point(problem, p, dx_reduced, dx);
  } else {
    // Summed apart and then added, as the reduction of one thread does.
    double points_product = 0;
    for (int p = 0; p < point_count; ++p)
      points_product += substitute_point(problem, p, dx_reduced, dx);
    product += points_product;
  }
  if (dx_dot_b) *dx_dot_b = product;
  return dx;
}

// Point p's correction dx_p = C_p^-1 (b_p - E_p^T dx_r) into dx; returns its
// share (E_p^T dx_r)^T C_p^-1 b_p + dx_p^T b_p of dx^T b.
double NormalEquations::substitute_point(const Problem& problem, int p,
                                         const Eigen::VectorXd& dx_reduced,
                                         Eigen::VectorXd& dx) const {
  const PointCache& cache = point_cache_[p];
  const double* E = E_values_.data() + E_begin_[p];
  Eigen::Vector3d coupling = Eigen::Vector3d::Zero();  // E_p^T dx_r
  for (auto k = slot_begin_[p]; k < slot_begin_[p + 1]; ++k) {
    const int ra = slots_[k].reduced;
    const int na = S_.block_size(ra);
    with_size(na, [&](auto size_a) {
      constexpr int Na = decltype(size_a)::value;
      coupling.noalias() += ConstCouplingMap<Na>(E + slots_[k].E_offset, na, 3)
                                .transpose()
                                .lazyProduct(Eigen::Map<const Eigen::Matrix<double, Na, 1>>(
                                    dx_reduced.data() + S_.block_start(ra), na));
    });
  }
  const Eigen::Vector3d dx_p = cache.C_inverse * (cache.b - coupling);
  dx.segment<3>(problem.offset(points_[p])) = dx_p;
  return coupling.dot(cache.C_inverse * cache.b) + dx_p.dot(cache.b);
}

}  // namespace alidade::lsq
