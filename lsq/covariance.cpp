// Selected inverse of the reduced system plus point back-substitution; see covariance.hpp.
//
// The cofactor blocks of reduced-block pairs on the pattern of S (every pair
// that shares an observation or a point) are gathered once from the
// selected inverse into a copy of S's layout, so that the point blocks and
// the reliability read dense blocks instead of single entries; pairs
// outside that pattern (but on the factor's) are read entry by entry.
// Each point keeps Q_pr for its reduced blocks side by side in one 3 x n
// matrix.
#include "alidade/lsq/covariance.hpp"

#include "alidade/base/huge_pages.hpp"
#include "alidade/lsq/adjustment.hpp"
#include "alidade/lsq/detail/block_size_dispatch.hpp"
#include "alidade/lsq/detail/linearized_system.hpp"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <stdexcept>

namespace alidade::lsq {

namespace {

using ConstBlock = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>;

// Q_pr of every point for the reduced blocks it is coupled to (or seen with
// through rejected observations), in flat arrays: point p has the slots
// slot_begin[p] .. slot_begin[p + 1] - 1; slot k holds reduced block
// slot_reduced[k], whose columns start at slot_column[k] of the point's
// 3 x n matrix, stored column-major at values + value_begin[p]. One
// allocation for all points instead of three per point, and the values on
// large pages (base/huge_pages.hpp): 150 MB for the 2000-photo block of bench/.
struct PointCofactorTable {
  std::vector<std::int64_t> slot_begin, value_begin;
  std::vector<int> slot_reduced, slot_column;
  base::LargeVector<double> values;

  int columns(int p) const { return static_cast<int>((value_begin[p + 1] - value_begin[p]) / 3); }
  Eigen::Map<Eigen::Matrix<double, 3, Eigen::Dynamic>> Q_pr(int p) {
    return {values.data() + value_begin[p], 3, columns(p)};
  }
  Eigen::Map<const Eigen::Matrix<double, 3, Eigen::Dynamic>> Q_pr(int p) const {
    return {values.data() + value_begin[p], 3, columns(p)};
  }
  // Slot of reduced block r at point p, or -1.
  std::int64_t find(int p, int r) const {
    for (std::int64_t k = slot_begin[p]; k < slot_begin[p + 1]; ++k)
      if (slot_reduced[k] == r) return k;
    return -1;
  }
};

}  // namespace

struct Covariance::Impl {
  const Problem* problem = nullptr;
  std::vector<int> reduced_index;     // block -> reduced index or -1
  std::vector<int> reduced_block_id;  // reduced index -> block
  std::unique_ptr<SelectedInverse> inverse;
  // S^-1 on the pattern of S: blocks (r, c), r <= c, laid out like S's values.
  std::optional<BlockSparseMatrix> Q_reduced;
  std::vector<int> point_index;  // block -> point index or -1
  // The full cofactor matrix of the blocks Problem::has_joint_cofactors
  // marks: block b at rows joint_start[b] .. + size (-1: not marked).
  std::vector<int> joint_start;
  Eigen::MatrixXd Q_joint;
  base::LargeVector<Eigen::Matrix3d> Q_pp;
  PointCofactorTable points;

  int size(int r) const { return Q_reduced->block_size(r); }

  // Block (r, c), r <= c, of Q_reduced; has data() == nullptr outside the pattern of S.
  ConstBlock stored(int r, int c) const {
    const auto offset = Q_reduced->block_offset(r, c);
    const double* data = offset < 0 ? nullptr : Q_reduced->values().data() + offset;
    return ConstBlock(data, size(r), size(c), Eigen::OuterStride<>(Q_reduced->column_stride(c)));
  }

  void reduced_block(int ra, int rb, Eigen::MatrixXd& out) const {
    if (const ConstBlock block = stored(std::min(ra, rb), std::max(ra, rb)); block.data()) {
      if (ra <= rb)
        out = block;
      else
        out = block.transpose();
      return;
    }
    const int na = size(ra), nb = size(rb);
    const int sa = Q_reduced->block_start(ra), sb = Q_reduced->block_start(rb);
    if (!inverse->contains(sa, sb)) {
      out = Q_joint.block(joint_start[reduced_block_id[ra]], joint_start[reduced_block_id[rb]], na,
                          nb);
      return;
    }
    out.resize(na, nb);
    for (int i = 0; i < na; ++i)
      for (int j = 0; j < nb; ++j) out(i, j) = (*inverse)(sa + i, sb + j);
  }
};

namespace {

// Q_reduced's values: every block of S's pattern read from the selected inverse.
void gather_reduced_cofactors(Covariance::Impl& impl) {
  BlockSparseMatrix& Q = *impl.Q_reduced;
  const SelectedInverse& inverse = *impl.inverse;
#pragma omp parallel for schedule(dynamic, 16)
  for (int c = 0; c < Q.block_count(); ++c)
    for (int r : Q.column_blocks(c)) {
      auto block = Q.block(Q.values().data(), r, c);
      const int sr = Q.block_start(r), sc = Q.block_start(c);
      for (int j = 0; j < block.cols(); ++j)
        for (int i = 0; i < block.rows(); ++i) block(i, j) = inverse(sr + i, sc + j);
    }
}

// Q_pp = C^-1 + C^-1 E^T Q_cc E C^-1 and Q_pr = -C^-1 E^T Q_cc of point p,
// from the point's C^-1 and couplings E kept by the last assembly. Its slots
// cover the reduced blocks of all its observations, active or not: those
// seen only through rejected observations have E = 0 but still a cofactor
// with the point, which the test of the rejected observation as a
// prediction needs.
void point_cofactors(const NormalEquations& ne, Covariance::Impl& impl, int p,
                     Eigen::MatrixXd& scratch) {
  PointCofactorTable& table = impl.points;
  const std::int64_t first = table.slot_begin[p];
  const int nr = static_cast<int>(table.slot_begin[p + 1] - first);
  const int* reduced = table.slot_reduced.data() + first;
  const int* column = table.slot_column.data() + first;
  // G^T = sum_b E_b^T Q_ba (3 x n_a per a), so that E^T Q E = sum_a G_a^T E_a;
  // it is formed in the point's Q_pr storage and turned into Q_pr at the end.
  // The products are a few rows by a few columns: coefficient-based
  // (lazyProduct) and of fixed size for the common block sizes.
  auto Gt = table.Q_pr(p);
  Gt.setZero();
  for (int a = 0; a < nr; ++a) {
    const int ra = reduced[a], na = impl.size(ra);
    with_size(na, [&](auto size_a) {
      constexpr int Na = decltype(size_a)::value;
      Eigen::Map<Eigen::Matrix<double, 3, Na>> Gt_a(Gt.data() + 3 * column[a], 3, na);
      for (int b = 0; b < nr; ++b) {
        const int rb = reduced[b], nb = impl.size(rb);
        const double* E_b = ne.point_coupling(p, b).data();
        const ConstBlock block = impl.stored(std::min(ra, rb), std::max(ra, rb));
        with_size(nb, [&](auto size_b) {
          constexpr int Nb = decltype(size_b)::value;
          const Eigen::Map<const Eigen::Matrix<double, Nb, 3>> E(E_b, nb, 3);
          if (!block.data()) {
            impl.reduced_block(rb, ra, scratch);
            Gt_a.noalias() += E.transpose().lazyProduct(scratch);
          } else if (rb <= ra) {
            using Q = Eigen::Map<const Eigen::Matrix<double, Nb, Na>, 0, Eigen::OuterStride<>>;
            Gt_a.noalias() += E.transpose().lazyProduct(
                Q(block.data(), nb, na, Eigen::OuterStride<>(block.outerStride())));
          } else {
            using Q = Eigen::Map<const Eigen::Matrix<double, Na, Nb>, 0, Eigen::OuterStride<>>;
            Gt_a.noalias() += E.transpose().lazyProduct(
                Q(block.data(), na, nb, Eigen::OuterStride<>(block.outerStride())).transpose());
          }
        });
      }
    });
  }
  Eigen::Matrix3d EtQE = Eigen::Matrix3d::Zero();
  for (int a = 0; a < nr; ++a) {
    const int na = impl.size(reduced[a]);
    with_size(na, [&](auto size_a) {
      constexpr int Na = decltype(size_a)::value;
      const Eigen::Map<const Eigen::Matrix<double, 3, Na>> Gt_a(Gt.data() + 3 * column[a], 3, na);
      EtQE.noalias() += Gt_a.lazyProduct(
          Eigen::Map<const Eigen::Matrix<double, Na, 3>>(ne.point_coupling(p, a).data(), na, 3));
    });
  }
  const Eigen::Matrix3d& C_inverse = ne.point_C_inverse(p);
  impl.Q_pp[p] = C_inverse + C_inverse * EtQE * C_inverse;
  for (int j = 0; j < Gt.cols(); ++j) {
    const Eigen::Vector3d g = Gt.col(j);
    Gt.col(j).noalias() = -C_inverse * g;
  }
}

// Whether marked reduced block r has a marked partner whose cofactor block
// the selected inverse does not hold.
bool needs_joint_columns(const Covariance::Impl& impl, const std::vector<int>& marked, int r) {
  const BlockSparseMatrix& S = *impl.Q_reduced;
  for (const int t : marked)
    if (S.block_offset(std::min(r, t), std::max(r, t)) < 0 &&
        !impl.inverse->contains(S.block_start(r), S.block_start(t)))
      return true;
  return false;
}

// Q_joint: S^-1 at the marked blocks' free components, one block of the
// inverse from solves restricted to the tree above them
// (LinearSolver::inverse_block); only when a marked pair lies outside the
// selected inverse (reduced_block reads Q_joint only there, and the pairs
// on the pattern keep its values). Fixed components have zero rows and
// columns (cofactor() zeroes them anyway).
void gather_joint_cofactors(const Problem& problem, const LinearSolver& solver,
                            Covariance::Impl& impl) {
  const BlockSparseMatrix& S = *impl.Q_reduced;
  std::vector<int> marked;  // reduced indices
  int m = 0;
  impl.joint_start.assign(problem.block_count(), -1);
  for (int r = 0; r < S.block_count(); ++r) {
    const BlockId b = impl.reduced_block_id[r];
    if (!problem.has_joint_cofactors(b)) continue;
    marked.push_back(r);
    impl.joint_start[b] = m;
    m += S.block_size(r);
  }
  impl.Q_joint.setZero(m, m);
  const bool needed = std::any_of(marked.begin(), marked.end(),
                                  [&](int r) { return needs_joint_columns(impl, marked, r); });
  if (!needed) return;
  std::vector<int> scalar, joint;  // free components: index in S and in Q_joint
  for (const int r : marked) {
    const BlockId b = impl.reduced_block_id[r];
    for (int c = 0; c < S.block_size(r); ++c) {
      if (problem.state(b, c) == ComponentState::fixed) continue;
      scalar.push_back(S.block_start(r) + c);
      joint.push_back(impl.joint_start[b] + c);
    }
  }
  const Eigen::MatrixXd block = solver.inverse_block(scalar);
  for (std::size_t j = 0; j < joint.size(); ++j)
    for (std::size_t i = 0; i < joint.size(); ++i)
      impl.Q_joint(joint[i], joint[j]) =
          block(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
}

// The slots of every point (from the normal equations) and room for its Q_pr.
void lay_out_points(const NormalEquations& ne, Covariance::Impl& impl) {
  PointCofactorTable& table = impl.points;
  const int np = ne.point_count();
  table.slot_begin.assign(np + 1, 0);
  table.value_begin.assign(np + 1, 0);
  for (int p = 0; p < np; ++p)
    table.slot_begin[p + 1] = table.slot_begin[p] + ne.point_slot_count(p);
  table.slot_reduced.resize(table.slot_begin[np]);
  table.slot_column.resize(table.slot_begin[np]);
  for (int p = 0; p < np; ++p) {
    int columns = 0;
    for (int a = 0; a < ne.point_slot_count(p); ++a) {
      const std::int64_t k = table.slot_begin[p] + a;
      table.slot_reduced[k] = ne.point_slot_reduced(p, a);
      table.slot_column[k] = columns;
      columns += impl.size(table.slot_reduced[k]);
    }
    table.value_begin[p + 1] = table.value_begin[p] + 3 * static_cast<std::int64_t>(columns);
  }
  table.values.resize(table.value_begin[np]);
}

std::unique_ptr<Covariance::Impl> make_impl(const Problem& problem, LinearizedSystem& system) {
  auto impl = std::make_unique<Covariance::Impl>();
  impl->problem = &problem;
  NormalEquations& ne = system.equations;
  if (!ne.assemble(problem, 0.0))
    throw CofactorsUnavailable("covariance: an observation model is undefined at the estimates");
  if (!ne.undetermined_points().empty() || !system.solver->factorize(ne.reduced_matrix()))
    throw CofactorsUnavailable("covariance: the normal equations are singular at the estimates");
  impl->inverse = system.solver->selected_inverse();
  impl->Q_reduced.emplace(ne.reduced_matrix());
  gather_reduced_cofactors(*impl);
  impl->reduced_index.assign(problem.block_count(), -1);
  impl->point_index.assign(problem.block_count(), -1);
  impl->reduced_block_id.resize(ne.reduced_block_count());
  for (int r = 0; r < ne.reduced_block_count(); ++r) {
    impl->reduced_index[ne.reduced_block(r)] = r;
    impl->reduced_block_id[r] = ne.reduced_block(r);
  }
  gather_joint_cofactors(problem, *system.solver, *impl);
  const int np = ne.point_count();
  impl->Q_pp.resize(np);
  lay_out_points(ne, *impl);
#pragma omp parallel
  {
    Eigen::MatrixXd scratch;
#pragma omp for schedule(dynamic, 64)
    for (int p = 0; p < np; ++p) point_cofactors(ne, *impl, p, scratch);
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
  if (ra >= 0 && rb >= 0)
    return d.Q_reduced->block_offset(std::min(ra, rb), std::max(ra, rb)) >= 0 ||
           d.inverse->contains(d.Q_reduced->block_start(ra), d.Q_reduced->block_start(rb)) ||
           (d.joint_start[a] >= 0 && d.joint_start[b] >= 0);
  if (pa >= 0 && pb >= 0) return a == b;
  if (pa >= 0) return d.points.find(pa, rb) >= 0;
  return d.points.find(pb, ra) >= 0;
}

Covariance::StoredBlock Covariance::stored_cofactor(BlockId a, BlockId b) const {
  const Impl& d = *impl_;
  const int ra = d.reduced_index[a], rb = d.reduced_index[b];
  const int pa = d.point_index[a], pb = d.point_index[b];
  if (ra >= 0 && rb >= 0) {
    const ConstBlock block = d.stored(std::min(ra, rb), std::max(ra, rb));
    return {block.data(), static_cast<int>(block.outerStride()), ra > rb};
  }
  if (pa >= 0 && pb >= 0) return a == b ? StoredBlock{d.Q_pp[pa].data(), 3, false} : StoredBlock{};
  const int p = pa >= 0 ? pa : pb, r = pa >= 0 ? rb : ra;
  if (p < 0 || r < 0) return {};
  const std::int64_t k = d.points.find(p, r);
  if (k < 0) return {};
  return {d.points.Q_pr(p).data() + 3 * static_cast<std::int64_t>(d.points.slot_column[k]), 3,
          pb >= 0};
}

Eigen::MatrixXd Covariance::cofactor(BlockId a, BlockId b) const {
  Eigen::MatrixXd Q;
  cofactor(a, b, Q);
  return Q;
}

void Covariance::cofactor(BlockId a, BlockId b, Eigen::MatrixXd& Q) const {
  const Impl& d = *impl_;
  const Problem& problem = *d.problem;
  if (!has_cofactor(a, b))
    throw std::out_of_range("cofactor: blocks " + problem.block_name(a) + " and " +
                            problem.block_name(b) + " share no observation");
  const int ra = d.reduced_index[a], rb = d.reduced_index[b];
  const int pa = d.point_index[a], pb = d.point_index[b];
  if ((ra < 0 && pa < 0) || (rb < 0 && pb < 0)) {
    Q.setZero(problem.block_size(a), problem.block_size(b));
    return;
  }
  if (ra >= 0 && rb >= 0) {
    d.reduced_block(ra, rb, Q);
  } else if (pa >= 0 && pb >= 0) {
    Q = d.Q_pp[pa];
  } else if (pa >= 0) {
    Q = d.points.Q_pr(pa).middleCols(d.points.slot_column[d.points.find(pa, rb)], d.size(rb));
  } else {
    Q = d.points.Q_pr(pb)
            .middleCols(d.points.slot_column[d.points.find(pb, ra)], d.size(ra))
            .transpose();
  }
  // Fixed components inside free blocks carry an identity row; their cofactor is 0.
  for (int i = 0; i < Q.rows(); ++i)
    if (problem.state(a, i) == ComponentState::fixed) Q.row(i).setZero();
  for (int j = 0; j < Q.cols(); ++j)
    if (problem.state(b, j) == ComponentState::fixed) Q.col(j).setZero();
}

Covariance Adjustment::covariance() const {
  if (!system_ && options_.validate().empty())
    throw std::logic_error("adjustment: covariance() after release_structure()");
  if (!system_)
    throw std::runtime_error("covariance: invalid solver options: " + options_.validate());
  return Covariance(make_impl(problem_, *system_));
}

}  // namespace alidade::lsq
