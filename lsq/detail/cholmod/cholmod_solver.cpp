// Supernodal Cholesky of the normal matrix on CHOLMOD's symbolic analysis;
// see linear_solver.hpp.
//
// The matrix handed to CHOLMOD is a cholmod_sparse header over the
// BlockSparseMatrix arrays (no copy). Analysis (ordering and symbolic
// factorisation) happens once in the constructor, for two candidate block
// orderings (block_ordering.hpp) of which the cheaper is kept; factorize()
// is numeric only: by default the tree-parallel supernodal factorisation of
// supernodal_numeric.hpp, which also solves with the factor, or, with
// Factorization::cholmod, CHOLMOD's cholmod_factorize and cholmod_solve.
// Both write CHOLMOD's supernodal layout, so the pivots, the null vectors
// (CHOLMOD's solve in either case) and the selected inverse read the factor
// the same way. CHOLMOD allocates through base::large_malloc (base/huge_pages.hpp): the
// factor of a large block is hundreds of megabytes.
#include "alidade/base/huge_pages.hpp"
#include "alidade/base/thread_policy.hpp"
#include "alidade/lsq/detail/cholmod/block_ordering.hpp"
#include "alidade/lsq/detail/cholmod/cholmod_header.hpp"
#include "alidade/lsq/detail/cholmod/supernodal_numeric.hpp"
#include "alidade/lsq/detail/inverse_block.hpp"
#include "alidade/lsq/detail/linear_solver.hpp"
#include "alidade/lsq/detail/selected_inverse.hpp"

#include <cholmod.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <string>

namespace alidade::lsq {
namespace {

// SuiteSparse's allocator is process-wide; set once, before the first
// cholmod_start.
void use_large_allocator_in_cholmod() {
  static std::once_flag once;
  std::call_once(once, [] {
    SuiteSparse_config.malloc_func = base::large_malloc;
    SuiteSparse_config.calloc_func = base::large_calloc;
    SuiteSparse_config.realloc_func = std::realloc;
    SuiteSparse_config.free_func = base::large_free;
  });
}

class CholmodInverse final : public SelectedInverse {
 public:
  // `factor.values` is read here only; the pattern is kept for the lookups.
  CholmodInverse(SupernodalFactor factor, std::vector<int> inverse_permutation)
      : factor_(std::move(factor)),
        inverse_permutation_(std::move(inverse_permutation)),
        z_(takahashi_inverse(factor_)) {
    factor_.values = nullptr;
  }

  double operator()(int i, int j) const override {
    const long pos = position(i, j);
    if (pos < 0) throw std::out_of_range("selected inverse: entry outside the factor pattern");
    return z_[pos];
  }
  bool contains(int i, int j) const override { return position(i, j) >= 0; }

 private:
  long position(int i, int j) const {
    int a = inverse_permutation_[i], b = inverse_permutation_[j];
    if (a < b) std::swap(a, b);
    return factor_position(factor_, a, b);
  }
  SupernodalFactor factor_;
  std::vector<int> inverse_permutation_;
  base::LargeVector<double> z_;
};

// BLAS threads for CHOLMOD's numeric calls, one thread again afterwards:
// elsewhere lsq calls BLAS from threads of its own (the tree-parallel
// factorisation, the selected inverse), where BLAS threads of BLAS's own
// would only compete for the cores.
class BlasThreads {
 public:
  explicit BlasThreads(int threads) { set(threads); }
  ~BlasThreads() { set(1); }
  BlasThreads(const BlasThreads&) = delete;
  BlasThreads& operator=(const BlasThreads&) = delete;
  static void set(int threads) { base::set_blas_threads(threads); }
};

class CholmodSolver final : public LinearSolver {
 public:
  CholmodSolver(const BlockSparseMatrix& S, const std::vector<bool>& order_last, int threads,
                Factorization factorization)
      : threads_(std::max(1, threads)) {
    BlasThreads::set(1);
    use_large_allocator_in_cholmod();
    cholmod_start(&common_);
    configure();
    analyse(S, order_last);
    // A numeric L L^T supernodal factor, its values allocated and written by
    // factorize().
    if (!cholmod_change_factor(CHOLMOD_REAL, 1, 1, 1, 1, factor_, &common_) ||
        factor_->x == nullptr)
      throw std::runtime_error("CHOLMOD: no memory for the factor (status " +
                               std::to_string(common_.status) + ")");
    if (factorization == Factorization::tree)
      numeric_ = std::make_unique<SupernodalNumeric>(*factor_, S, threads_);
  }

  std::string ordering_description() const override {
    size_t nonzeros = 0;
    const int* super = static_cast<const int*>(factor_->super);
    const int* pi = static_cast<const int*>(factor_->pi);
    for (size_t s = 0; s < factor_->nsuper; ++s) {
      const size_t columns = super[s + 1] - super[s], rows = pi[s + 1] - pi[s];
      nonzeros += columns * rows - columns * (columns - 1) / 2;
    }
    char text[224];
    const int length =
        std::snprintf(text, sizeof text, "%s, %.3g factor entries, %.3g flops per factorisation",
                      block_ordering_name(ordering_), static_cast<double>(nonzeros), flops_);
    const size_t rest = sizeof text - static_cast<size_t>(length);
    if (numeric_)
      std::snprintf(text + length, rest, ", %.0f %% of them above the tree cut for %d threads",
                    100 * numeric_->top_share(), numeric_->threads());
    else
      std::snprintf(text + length, rest, ", CHOLMOD's numeric factorisation on %d BLAS threads",
                    threads_);
    return text;
  }

  ~CholmodSolver() override {
    cholmod_free_factor(&factor_, &common_);
    cholmod_finish(&common_);
  }

  bool factorize(const BlockSparseMatrix& S) override {
    if (!numeric_) return cholmod_numeric_factorize(S);
    const bool positive_definite = numeric_->factorize(S, static_cast<double*>(factor_->x));
    factor_->minor = positive_definite ? factor_->n : 0;
    return positive_definite;
  }

  void solve(Eigen::VectorXd& b) const override {
    if (numeric_) {
      numeric_->solve(static_cast<const double*>(factor_->x),
                      static_cast<const int*>(factor_->Perm), b.data());
      return;
    }
    cholmod_dense B = dense_header(b);
    cholmod_dense* x = nullptr;
    {
      const BlasThreads blas(threads_);
      x = cholmod_solve(CHOLMOD_A, factor_, &B, &common_);
    }
    if (x == nullptr)
      throw std::runtime_error("CHOLMOD solve failed (status " + std::to_string(common_.status) +
                               ")");
    std::copy_n(static_cast<const double*>(x->x), b.size(), b.data());
    cholmod_free_dense(&x, &common_);
  }

  std::vector<double> equilibrated_pivots(const BlockSparseMatrix& S) const override {
    const int n = static_cast<int>(factor_->n);
    std::vector<double> pivots(n, 0.0);
    const int* perm = static_cast<const int*>(factor_->Perm);
    const double* x = static_cast<const double*>(factor_->x);
    const int* super = static_cast<const int*>(factor_->super);
    const int* pi = static_cast<const int*>(factor_->pi);
    const int* px = static_cast<const int*>(factor_->px);
    for (size_t s = 0; s < factor_->nsuper; ++s) {
      const int nsrow = pi[s + 1] - pi[s];
      for (int j = super[s]; j < super[s + 1]; ++j) {
        const int local = j - super[s];
        const double l = x[px[s] + static_cast<long>(local) * nsrow + local];
        const double diag = S.coefficient(perm[j], perm[j]);
        pivots[j] = diag > 0 ? l * l / diag : 0.0;
      }
    }
    return pivots;
  }

  std::vector<int> factor_order() const override {
    const int* perm = static_cast<const int*>(factor_->Perm);
    return std::vector<int>(perm, perm + factor_->n);
  }

  Eigen::VectorXd null_vector(int factor_column) const override {
    const int n = static_cast<int>(factor_->n);
    Eigen::VectorXd e = Eigen::VectorXd::Unit(n, factor_column);
    cholmod_dense E = dense_header(e);
    cholmod_dense* y = cholmod_solve(CHOLMOD_Lt, factor_, &E, &common_);
    cholmod_dense Y = *y;
    cholmod_dense* x = cholmod_solve(CHOLMOD_Pt, factor_, &Y, &common_);
    Eigen::VectorXd result = Eigen::Map<const Eigen::VectorXd>(static_cast<double*>(x->x), n);
    cholmod_free_dense(&y, &common_);
    cholmod_free_dense(&x, &common_);
    return result;
  }

  std::unique_ptr<SelectedInverse> selected_inverse() const override {
    return std::make_unique<CholmodInverse>(supernodal_factor(), factor_positions());
  }

  Eigen::MatrixXd inverse_block(const std::vector<int>& indices) const override {
    return lsq::inverse_block(supernodal_factor(), factor_positions(), indices, threads_);
  }

 private:
  // The numeric factor's layout and values (selected_inverse.hpp).
  SupernodalFactor supernodal_factor() const {
    if (!factor_->is_super || !factor_->is_ll || factor_->xtype != CHOLMOD_REAL)
      throw std::logic_error("inverse of the factor: needs a numeric supernodal L L^T factor");
    const int n = static_cast<int>(factor_->n), ns = static_cast<int>(factor_->nsuper);
    const int* super = static_cast<const int*>(factor_->super);
    const int* pi = static_cast<const int*>(factor_->pi);
    const int* px = static_cast<const int*>(factor_->px);
    const int* ls = static_cast<const int*>(factor_->s);
    SupernodalFactor f;
    f.n = n;
    f.first_column.assign(super, super + ns + 1);
    f.row_pointer.assign(pi, pi + ns + 1);
    f.rows.assign(ls, ls + pi[ns]);
    f.value_pointer.assign(px, px + ns + 1);
    f.supernode_of.resize(n);
    for (int s = 0; s < ns; ++s)
      std::fill(f.supernode_of.begin() + super[s], f.supernode_of.begin() + super[s + 1], s);
    f.values = static_cast<const double*>(factor_->x);
    return f;
  }

  // The factor position of each original index (the inverse of Perm).
  std::vector<int> factor_positions() const {
    const int n = static_cast<int>(factor_->n);
    std::vector<int> inverse(n);
    const int* perm = static_cast<const int*>(factor_->Perm);
    for (int k = 0; k < n; ++k) inverse[perm[k]] = k;
    return inverse;
  }

  void configure() {
    common_.supernodal = CHOLMOD_SUPERNODAL;
    common_.print = 0;  // statuses are handled here, not printed
    // The values of a factorisation that failed are never read (see
    // LinearSolver::factorize), so CHOLMOD stops at the failing supernode.
    common_.quick_return_if_not_posdef = 1;
    // Relaxed supernode amalgamation: merge supernodes of up to 8 columns
    // always, and larger ones while they hold at most 80 % / 30 % / 10 %
    // explicit zeros (CHOLMOD's defaults: 4 columns, 80 % / 10 % / 5 %). The
    // reduced system's blocks (6 columns per photo) make many small
    // supernodes; merging them costs about 20 % more factor entries but
    // gives BLAS calls large enough to run at full speed, which more than
    // repays the extra entries. Merging more (16 columns, 90 % / 50 % /
    // 20 %) adds 25 % more entries and saves no time. The measurements are
    // in bench/README.md, "Factorisation settings".
    common_.nrelax[0] = 8;
    common_.nrelax[1] = 64;
    common_.nrelax[2] = 128;
    common_.zrelax[0] = 0.8;
    common_.zrelax[1] = 0.3;
    common_.zrelax[2] = 0.1;
    common_.nmethods = 1;
    common_.method[0].ordering = CHOLMOD_GIVEN;
    common_.postorder = 1;
  }

  // Symbolic analysis with each candidate ordering; the one needing fewer
  // factorisation flops is kept (minimum degree on ties).
  void analyse(const BlockSparseMatrix& S, const std::vector<bool>& order_last) {
    cholmod_sparse A = cholmod_header(S);
    for (BlockOrderingMethod method :
         {BlockOrderingMethod::minimum_degree, BlockOrderingMethod::nested_dissection}) {
      std::vector<int> permutation =
          scalar_permutation(S, block_ordering(S, order_last, method, common_));
      cholmod_factor* candidate = cholmod_analyze_p(&A, permutation.data(), nullptr, 0, &common_);
      if (candidate == nullptr || common_.status < CHOLMOD_OK) {
        cholmod_free_factor(&candidate, &common_);
        continue;
      }
      if (factor_ == nullptr || common_.fl < flops_) {
        cholmod_free_factor(&factor_, &common_);
        factor_ = candidate;
        flops_ = common_.fl;
        ordering_ = method;
      } else {
        cholmod_free_factor(&candidate, &common_);
      }
    }
    if (factor_ == nullptr)
      throw std::runtime_error("CHOLMOD analysis failed (status " + std::to_string(common_.status) +
                               ")");
  }

  // CHOLMOD's numeric factorisation into the analysed supernodal factor.
  bool cholmod_numeric_factorize(const BlockSparseMatrix& S) {
    cholmod_sparse A = cholmod_header(S);
    {
      const BlasThreads blas(threads_);
      cholmod_factorize(&A, factor_, &common_);
    }
    if (common_.status == CHOLMOD_NOT_POSDEF) return false;
    if (common_.status < CHOLMOD_OK)
      throw std::runtime_error("CHOLMOD factorisation failed (status " +
                               std::to_string(common_.status) + ")");
    return factor_->minor == factor_->n;
  }

  static cholmod_dense dense_header(Eigen::VectorXd& v) {
    cholmod_dense B{};
    B.nrow = static_cast<size_t>(v.size());
    B.ncol = 1;
    B.nzmax = B.nrow;
    B.d = B.nrow;
    B.x = v.data();
    B.xtype = CHOLMOD_REAL;
    B.dtype = CHOLMOD_DOUBLE;
    return B;
  }

  int threads_;  // of the tree-parallel factorisation, or of BLAS in CHOLMOD's
  mutable cholmod_common common_{};
  cholmod_factor* factor_ = nullptr;
  std::unique_ptr<SupernodalNumeric> numeric_;  // Factorization::tree only
  double flops_ = 0;
  BlockOrderingMethod ordering_ = BlockOrderingMethod::minimum_degree;
};

}  // namespace

std::unique_ptr<LinearSolver> make_cholmod_solver(const BlockSparseMatrix& pattern,
                                                  const std::vector<bool>& order_last, int threads,
                                                  Factorization factorization) {
  return std::make_unique<CholmodSolver>(pattern, order_last, threads, factorization);
}

}  // namespace alidade::lsq
