// Normal-equation terms of one observation with run-time sizes; see normal_terms.hpp.
#include "alidade/lsq/normal_terms.hpp"

#include "alidade/lsq/observation_model.hpp"

#include <vector>

namespace alidade::lsq {

const bool kWideProducts = [] {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") != 0;
}();

bool add_dynamic_terms(const ObservationModel& model, const NormalTermTargets& t) {
  using RowMajorMap =
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;
  using Block = Eigen::Map<Eigen::MatrixXd, 0, Eigen::OuterStride<>>;
  const int m = model.residual_size();
  const auto sizes = model.block_sizes();
  const int K = static_cast<int>(sizes.size());
  // Per-thread buffers, grown to the largest observation seen: no allocation
  // per observation once they fit.
  thread_local std::vector<double> residual, whitened, raw, weighted;
  thread_local std::vector<int> offset;
  offset.assign(K + 1, 0);
  for (int k = 0; k < K; ++k) offset[k + 1] = offset[k] + m * sizes[k];
  if (static_cast<int>(residual.size()) < m) residual.resize(m), whitened.resize(m);
  if (static_cast<int>(raw.size()) < offset[K]) raw.resize(offset[K]), weighted.resize(offset[K]);
  double* jacobians[kMaxObservationBlocks];
  for (int k = 0; k < K; ++k)
    jacobians[k] = (t.reduced[k] >= 0 || k == t.point) ? raw.data() + offset[k] : nullptr;
  if (!model.evaluate(t.data, t.values.data(), residual.data(), jacobians)) return false;

  const Eigen::Map<const Eigen::MatrixXd> W(t.W, m, m);
  Eigen::Map<Eigen::VectorXd> e(whitened.data(), m);
  e.noalias() = t.scale * (W * Eigen::Map<const Eigen::VectorXd>(residual.data(), m));
  for (int k = 0; k < K; ++k) {
    if (jacobians[k] == nullptr) continue;
    RowMajorMap A(weighted.data() + offset[k], m, sizes[k]);
    A.noalias() = t.scale * W.lazyProduct(RowMajorMap(jacobians[k], m, sizes[k]));
    jacobians[k] = A.data();
    if (t.fixed[k] != nullptr)
      for (int c = 0; c < sizes[k]; ++c)
        if (t.fixed[k][c]) A.col(c).setZero();
  }

  for (int k = 0; k < K; ++k) {
    if (jacobians[k] == nullptr) continue;
    const RowMajorMap Ak(jacobians[k], m, sizes[k]);
    if (k == t.point) {
      t.C->noalias() += Ak.transpose().lazyProduct(Ak);
      t.b->noalias() -= Ak.transpose().lazyProduct(e);
      for (int l = 0; l < K; ++l) {
        if (l == t.point || jacobians[l] == nullptr) continue;
        const RowMajorMap Al(jacobians[l], m, sizes[l]);
        Eigen::Map<Eigen::MatrixXd>(t.E[l], sizes[l], 3).noalias() +=
            Al.transpose().lazyProduct(Ak);
      }
      continue;
    }
    const int rk = t.reduced[k];
    Eigen::Map<Eigen::VectorXd>(t.rhs[k], sizes[k]).noalias() -= Ak.transpose().lazyProduct(e);
    Eigen::Map<Eigen::VectorXd>(t.diag[k], sizes[k]) += Ak.colwise().squaredNorm().transpose();
    Block(t.S_block[k * NormalTermTargets::K + k], sizes[k], sizes[k],
          Eigen::OuterStride<>(t.S_stride[k]))
        .noalias() += Ak.transpose().lazyProduct(Ak);
    for (int l = k + 1; l < K; ++l) {
      const int rl = t.reduced[l];
      if (rl < 0 || l == t.point) continue;
      const RowMajorMap Al(jacobians[l], m, sizes[l]);
      double* target = t.S_block[k * NormalTermTargets::K + l];
      if (rk <= rl) {
        Block S_kl(target, sizes[k], sizes[l], Eigen::OuterStride<>(t.S_stride[l]));
        S_kl.noalias() += Ak.transpose().lazyProduct(Al);
        if (rk == rl) S_kl.noalias() += Al.transpose().lazyProduct(Ak);
      } else {
        Block(target, sizes[l], sizes[k], Eigen::OuterStride<>(t.S_stride[k])).noalias() +=
            Al.transpose().lazyProduct(Ak);
      }
    }
  }
  return true;
}

}  // namespace alidade::lsq
