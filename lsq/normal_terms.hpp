// The normal-equation terms of one observation, the innermost loop of the
// assembly (lsq/detail/normal_equations.hpp).
//
// For one observation with residual r (m), Jacobians J_k (m x n_k), whitening
// W (W^T W = Q_ll^-1) and scale s = 1 / sqrt(f_g):
//
//     e = s W r,   A_k = s W J_k   (columns of fixed components zeroed),
//
// and for its reduced blocks k, l and its eliminated block p
//
//     S_kl += A_k^T A_l,   rhs_k -= A_k^T e,   diag_k += column norms of A_k^2,
//     C    += A_p^T A_p,   b     -= A_p^T e,   E_k    += A_k^T A_p.
//
// Where the terms go is a view, NormalTermTargets: for each block of the
// observation the destination of its terms, filled by the assembly. S_kl
// goes to the column-major block S_block[k][l] with a leading dimension;
// with the reduced order r of the blocks, block (k, l) is the matrix
// block (min(r_k, r_l), max(r_k, r_l)), transposed when r_k > r_l, and a
// block listed twice gets both orders. E_k is n_k x 3 column-major.
//
// This header is public because the fixed-size kernel is a template
// instantiated with each model's sizes: SizedObservationModel
// (observation_model.hpp) overrides ObservationModel::add_normal_terms with
// it. A model calls none of it. add_fixed_size_terms() works with Eigen
// fixed-size matrices and without any heap allocation; add_dynamic_terms()
// is the same for run-time sizes.
//
// The block products go through add_product() below: loops with the sizes
// as compile-time constants over pairs of rows in 2-wide vectors. (At these
// sizes, a 9 x 2 times 2 x 9 say, Eigen's product heuristic picks its
// blocked GEMM, whose packing costs more than the product, and its
// coefficient-based product into a strided block is not vectorised.) The
// products of two blocks of at least 6 parameters each go through
// add_block_product(), which on a processor with AVX2 takes four rows at a
// time (add_product_wide): every entry gets the same multiplications and
// additions in the same order, without fused multiply-adds, so that the
// result is the same to the last bit on every processor.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>

namespace alidade::lsq {

class ObservationModel;

// The most parameter blocks one observation may touch. Problem refuses an
// observation with more (Problem::add_observation); the assembly and
// Problem::evaluate hold this many blocks per observation.
inline constexpr int kMaxObservationBlocks = 16;

// Where one observation's terms go; filled by the assembly per observation.
// Per block k of the observation, in the model's order (K = kMaxObservationBlocks):
struct NormalTermTargets {
  static constexpr int K = kMaxObservationBlocks;

  const double* data = nullptr;                // the observation's constant data
  const double* W = nullptr;                   // m x m whitening, column-major
  double scale = 1.0;                          // 1 / sqrt(variance factor of the group)
  std::array<const double*, K> values{};       // current values
  std::array<int, K> reduced{};                // order in the reduced system, or -1: not in it
  std::array<const std::uint8_t*, K> fixed{};  // per component 1 = fixed; null: none
  int point = -1;                              // position of the eliminated block, or -1
  // Reduced blocks: their right-hand side and diagonal (n_k entries each),
  // S_kl at S_block[k * K + l] (both orders) with the leading dimension
  // S_stride[l] when r_k <= r_l, else S_stride[k].
  std::array<double*, K> rhs{};
  std::array<double*, K> diag{};
  std::array<double*, K * K> S_block{};
  std::array<int, K> S_stride{};
  // The eliminated block (point >= 0): C, b, and E_k of each reduced block k.
  Eigen::Matrix3d* C = nullptr;
  Eigen::Vector3d* b = nullptr;
  std::array<double*, K> E{};
};

// Run-time sizes: evaluates the model and adds its terms. Returns false where
// the model is undefined.
bool add_dynamic_terms(const ObservationModel& model, const NormalTermTargets& t);

namespace detail {

// Rows i, i + Width, ... (while a whole vector fits below `rows`) of one
// column of T += X^T y, in the compiler's generic vectors of Width doubles,
// each entry summed over d in order; returns the first row not done. Inlined
// into its caller, so that the vectors are those of the caller's target.
template <int Width, int Depth>
__attribute__((always_inline)) inline int add_rows(double* __restrict column,
                                                   const double* __restrict X, int x_stride,
                                                   const double* y, int i, int rows) {
  typedef double Vector __attribute__((vector_size(8 * Width)));
  for (; i + Width <= rows; i += Width) {
    Vector sum;
    __builtin_memcpy(&sum, column + i, sizeof sum);
    for (int d = 0; d < Depth; ++d) {
      Vector x;
      __builtin_memcpy(&x, X + d * x_stride + i, sizeof x);
      sum += x * y[d];
    }
    __builtin_memcpy(column + i, &sum, sizeof sum);
  }
  return i;
}

// The columns of T += sign X^T Y for fixed Rows and Depth: rows in vectors
// of the given widths, widest first (1: the odd row).
template <int Rows, int Depth, int Sign, int... Widths>
__attribute__((always_inline)) inline void add_columns(double* __restrict T, int ld,
                                                       const double* __restrict X, int x_stride,
                                                       const double* __restrict Y, int y_stride,
                                                       int cols) {
  for (int j = 0; j < cols; ++j) {
    double* column = T + static_cast<std::ptrdiff_t>(j) * ld;
    double y[Depth];
    for (int d = 0; d < Depth; ++d) y[d] = Sign * Y[d * y_stride + j];
    int i = 0;
    ((i = add_rows<Widths, Depth>(column, X, x_stride, y, i, Rows)), ...);
  }
}

}  // namespace detail

// T(i, j) += sign * sum_d X[d * x_stride + i] * Y[d * y_stride + j] for
// i < rows, j < cols, d < depth, T column-major with leading dimension ld:
// T += X^T Y for row-major X, Y (stride = their column count), or
// T += X Y^T for column-major X, Y (stride = their row count). A size given
// as a template argument (not Eigen::Dynamic) overrides the run-time one.
template <int Rows, int Cols, int Depth, int Sign = 1>
inline void add_product(double* __restrict T, int ld, const double* __restrict X, int x_stride,
                        const double* __restrict Y, int y_stride, int rows = Rows, int cols = Cols,
                        int depth = Depth) {
  const int nc = Cols != Eigen::Dynamic ? Cols : cols;
  if constexpr (Rows != Eigen::Dynamic && Depth != Eigen::Dynamic) {
    // Pairs of rows in 2-wide vectors (SSE2 on x86-64), the odd row last.
    detail::add_columns<Rows, Depth, Sign, 2, 1>(T, ld, X, x_stride, Y, y_stride, nc);
  } else {
    const int nr = Rows != Eigen::Dynamic ? Rows : rows;
    const int nd = Depth != Eigen::Dynamic ? Depth : depth;
    for (int j = 0; j < nc; ++j) {
      double* column = T + static_cast<std::ptrdiff_t>(j) * ld;
      for (int d = 0; d < nd; ++d) {
        const double y = Sign * Y[d * y_stride + j];
        for (int i = 0; i < nr; ++i) column[i] += X[d * x_stride + i] * y;
      }
    }
  }
}

// add_product for fixed Rows and Depth in 4-wide vectors (AVX2), then pairs,
// then the odd row: the same operations per entry as add_product. Only to
// be called where kWideProducts is true.
template <int Rows, int Cols, int Depth, int Sign = 1>
__attribute__((target("avx2"))) void add_product_wide(double* __restrict T, int ld,
                                                      const double* __restrict X, int x_stride,
                                                      const double* __restrict Y, int y_stride) {
  detail::add_columns<Rows, Depth, Sign, 4, 2, 1>(T, ld, X, x_stride, Y, y_stride, Cols);
}

// True where the processor (and the operating system) supports AVX2; set
// when the program starts.
extern const bool kWideProducts;

// add_product, through add_product_wide for two fixed sizes of at least 6
// where kWideProducts holds (below that the call costs more than the
// wider vectors save).
template <int Rows, int Cols, int Depth, int Sign = 1>
inline void add_block_product(double* __restrict T, int ld, const double* __restrict X,
                              int x_stride, const double* __restrict Y, int y_stride,
                              int rows = Rows, int cols = Cols, int depth = Depth) {
  if constexpr (Rows != Eigen::Dynamic && Cols != Eigen::Dynamic && Depth != Eigen::Dynamic &&
                Rows >= 6 && Cols >= 6) {
    if (kWideProducts)
      return add_product_wide<Rows, Cols, Depth, Sign>(T, ld, X, x_stride, Y, y_stride);
  }
  add_product<Rows, Cols, Depth, Sign>(T, ld, X, x_stride, Y, y_stride, rows, cols, depth);
}

namespace detail {

template <int Rows, int Cols>
using RowMajorJacobian =
    Eigen::Matrix<double, Rows, Cols, (Cols == 1 && Rows != 1) ? Eigen::ColMajor : Eigen::RowMajor>;

// The fixed-size kernel: M residuals, blocks of sizes N...; the whitened
// Jacobians lie in `A` one after the other (null `jacobians[k]`: not needed).
template <int M, int... N>
struct FixedSizeTerms {
  static constexpr int K = sizeof...(N);
  static constexpr std::array<int, K> sizes{N...};
  static constexpr std::array<int, K> offsets = [] {
    std::array<int, K> o{};
    for (int k = 1; k < K; ++k) o[k] = o[k - 1] + M * sizes[k - 1];
    return o;
  }();
  static constexpr int total = (0 + ... + (M * N));
  using Residual = Eigen::Matrix<double, M, 1>;
  template <int k>
  using JacobianMap = Eigen::Map<RowMajorJacobian<M, sizes[k]>>;
  template <int k>
  using ConstJacobianMap = Eigen::Map<const RowMajorJacobian<M, sizes[k]>>;

  template <int k>
  static void whiten(const NormalTermTargets& t, const Eigen::Matrix<double, M, M>& W, double* A,
                     double* const* jacobians) {
    if (jacobians[k] == nullptr) return;
    JacobianMap<k> Ak(A + offsets[k]);
    Ak = (t.scale * W.lazyProduct(Ak)).eval();
    if (t.fixed[k] != nullptr)
      for (int c = 0; c < sizes[k]; ++c)
        if (t.fixed[k][c]) Ak.col(c).setZero();
  }

  // E_l += A_l^T A_p for the point p = k.
  template <int k, int l>
  static void add_coupling(const NormalTermTargets& t, const double* A, double* const* jacobians) {
    if (l == t.point || jacobians[l] == nullptr) return;
    add_product<sizes[l], 3, M>(t.E[l], sizes[l], A + offsets[l], sizes[l], A + offsets[k], 3);
  }

  // S_kl for k < l.
  template <int k, int l>
  static void add_pair(const NormalTermTargets& t, const double* A, double* const* jacobians) {
    if constexpr (l > k) {
      constexpr int Nk = sizes[k], Nl = sizes[l];
      const int rk = t.reduced[k], rl = t.reduced[l];
      if (rl < 0 || l == t.point || jacobians[l] == nullptr) return;
      const double* Ak = A + offsets[k];
      const double* Al = A + offsets[l];
      double* target = t.S_block[k * NormalTermTargets::K + l];
      if (rk <= rl) {
        add_block_product<Nk, Nl, M>(target, t.S_stride[l], Ak, Nk, Al, Nl);
        if (rk == rl) add_block_product<Nl, Nk, M>(target, t.S_stride[l], Al, Nl, Ak, Nk);
      } else {
        add_block_product<Nl, Nk, M>(target, t.S_stride[k], Al, Nl, Ak, Nk);
      }
    }
  }

  template <int k, int... l>
  static void add_block(const NormalTermTargets& t, const Residual& e, const double* A,
                        double* const* jacobians, std::integer_sequence<int, l...>) {
    constexpr int Nk = sizes[k];
    if (jacobians[k] == nullptr) return;
    const ConstJacobianMap<k> Ak(A + offsets[k]);
    if (k == t.point) {
      if constexpr (Nk == 3) {
        t.C->noalias() += Ak.transpose().lazyProduct(Ak);
        t.b->noalias() -= Ak.transpose().lazyProduct(e);
        (add_coupling<k, l>(t, A, jacobians), ...);
      }
      return;
    }
    Eigen::Map<Eigen::Matrix<double, Nk, 1>>(t.rhs[k]).noalias() -= Ak.transpose().lazyProduct(e);
    Eigen::Map<Eigen::Matrix<double, Nk, 1>>(t.diag[k]) += Ak.colwise().squaredNorm().transpose();
    add_block_product<Nk, Nk, M>(t.S_block[k * NormalTermTargets::K + k], t.S_stride[k],
                                 A + offsets[k], Nk, A + offsets[k], Nk);
    (add_pair<k, l>(t, A, jacobians), ...);
  }

  template <class Evaluate, int... k>
  static bool run(const Evaluate& evaluate, const NormalTermTargets& t,
                  std::integer_sequence<int, k...> blocks) {
    double residual[M];
    double A[total];
    double* jacobians[K];
    for (int b = 0; b < K; ++b)
      jacobians[b] = (t.reduced[b] >= 0 || b == t.point) ? A + offsets[b] : nullptr;
    if (!evaluate(t.data, t.values.data(), residual, jacobians)) return false;
    const Eigen::Matrix<double, M, M> W = Eigen::Map<const Eigen::Matrix<double, M, M>>(t.W);
    const Residual e = t.scale * W * Eigen::Map<const Residual>(residual);
    (whiten<k>(t, W, A, jacobians), ...);
    (add_block<k>(t, e, A, jacobians, blocks), ...);
    return true;
  }
};

}  // namespace detail

// Compile-time sizes: M residuals, blocks of sizes N...; `evaluate` has the
// signature of ObservationModel::evaluate.
template <int M, int... N, class Evaluate>
bool add_fixed_size_terms(const Evaluate& evaluate, const NormalTermTargets& t) {
  static_assert(sizeof...(N) <= kMaxObservationBlocks);
  return detail::FixedSizeTerms<M, N...>::run(evaluate, t,
                                              std::make_integer_sequence<int, sizeof...(N)>{});
}

}  // namespace alidade::lsq
