// The fixed-size normal-equation terms of a SizedObservationModel agree with
// the run-time-size terms of the same observation: with and without an
// eliminated point, with reduced blocks in either order and with a fixed
// component.
#include "alidade/lsq/normal_terms.hpp"
#include "alidade/lsq/detail/block_sparse_matrix.hpp"
#include "lsq/pinhole_bundle.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace alidade;

namespace {

struct Terms {
  std::vector<double> S, rhs, diag, E;
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
};

// Blocks of the observation: 0 camera (6), 1 point (3), 2 focal (1).
// `order` gives each block's reduced index (-1: not reduced); `eliminate`
// makes block 1 the point.
Terms terms(bool fixed_size, std::vector<int> order, bool eliminate, bool fix_one) {
  static const testing::PinholeModel model;
  const double camera[6] = {0.3, -0.2, -10.0, 0.01, -0.02, 0.3};
  const double point[3] = {1.0, 2.0, 0.5};
  const double focal[1] = {1.5};
  const double data[2] = {0.1, -0.2};
  const double W[4] = {2.0, 0.3, 0.0, 1.5};  // lower triangular, column-major
  const std::uint8_t camera_fixed[6] = {0, 0, 1, 0, 0, 0};

  const int block_size[3] = {6, 3, 1};
  std::vector<int> reduced_size(3, 0);
  int n_reduced = 0;
  for (int k = 0; k < 3; ++k)
    if (order[k] >= 0) reduced_size[order[k]] = block_size[k], ++n_reduced;
  reduced_size.resize(n_reduced);
  std::vector<std::vector<int>> upper(n_reduced);
  for (int c = 0; c < n_reduced; ++c)
    for (int r = 0; r < c; ++r) upper[c].push_back(r);
  const lsq::BlockSparseMatrix S(reduced_size, upper);

  Terms out;
  out.S.assign(S.nonzero_count(), 0.0);
  out.rhs.assign(S.scalar_size(), 0.0);
  out.diag.assign(S.scalar_size(), 0.0);
  out.E.assign(3 * 7, 0.0);
  lsq::NormalTermTargets t;
  t.data = data;
  t.W = W;
  t.scale = 0.8;
  t.values = {camera, point, focal};
  t.point = eliminate ? 1 : -1;
  t.C = &out.C;
  t.b = &out.b;
  constexpr int K = lsq::NormalTermTargets::K;
  int E_offset = 0;
  for (int k = 0; k < 3; ++k) {
    t.reduced[k] = order[k];
    if (order[k] < 0) continue;
    t.rhs[k] = out.rhs.data() + S.block_start(order[k]);
    t.diag[k] = out.diag.data() + S.block_start(order[k]);
    t.S_stride[k] = S.column_stride(order[k]);
    t.E[k] = out.E.data() + E_offset;
    E_offset += 3 * block_size[k];
    for (int l = 0; l < 3; ++l)
      if (order[l] >= 0)
        t.S_block[k * K + l] = out.S.data() + S.block_offset(std::min(order[k], order[l]),
                                                             std::max(order[k], order[l]));
  }
  if (fix_one) t.fixed[0] = camera_fixed;
  const bool ok = fixed_size ? model.add_normal_terms(t) : lsq::add_dynamic_terms(model, t);
  REQUIRE(ok);
  return out;
}

void check_same(const std::vector<int>& order, bool eliminate, bool fix_one) {
  const Terms a = terms(true, order, eliminate, fix_one);
  const Terms b = terms(false, order, eliminate, fix_one);
  // The same products summed in the same order, up to the compiler's
  // choice of fused multiply-adds: rounding only.
  auto near = [](const std::vector<double>& x, const std::vector<double>& y) {
    double scale = 1e-300, diff = 0;
    for (size_t k = 0; k < x.size(); ++k) {
      scale = std::max(scale, std::abs(x[k]));
      diff = std::max(diff, std::abs(x[k] - y[k]));
    }
    return diff <= 1e-13 * scale;
  };
  CHECK(near(a.S, b.S));
  CHECK(near(a.rhs, b.rhs));
  CHECK(near(a.diag, b.diag));
  CHECK(near(a.E, b.E));
  CHECK((a.C - b.C).norm() <= 1e-13 * std::max(a.C.norm(), 1e-300));
  CHECK((a.b - b.b).norm() <= 1e-13 * std::max(a.b.norm(), 1e-300));
  // Something was added.
  CHECK(*std::max_element(a.diag.begin(), a.diag.end()) > 0);
}

}  // namespace

TEST_CASE("fixed-size and run-time-size terms agree with an eliminated point", "[lsq][terms]") {
  check_same({0, -1, 1}, true, false);
  check_same({1, -1, 0}, true, false);
  check_same({0, -1, 1}, true, true);
}

TEST_CASE("fixed-size and run-time-size terms agree with every block reduced", "[lsq][terms]") {
  check_same({0, 1, 2}, false, false);
  check_same({2, 0, 1}, false, true);
}

// The 4-wide block product gives add_product's bits: the same operations in
// the same order per entry, only wider vectors (normal_terms.hpp).
template <int Rows, int Cols, int Depth, int Sign>
void check_wide_product_bits() {
  std::vector<double> X(Depth * Rows), Y(Depth * Cols);
  for (size_t k = 0; k < X.size(); ++k) X[k] = std::sin(1.0 + 0.7 * k) * std::exp(0.3 * (k % 5));
  for (size_t k = 0; k < Y.size(); ++k) Y[k] = std::cos(2.0 + 1.3 * k) / (1.0 + k % 7);
  const int ld = Rows + 3;  // a block inside a larger column-major matrix
  std::vector<double> narrow(ld * Cols), wide(ld * Cols);
  for (size_t k = 0; k < narrow.size(); ++k) narrow[k] = wide[k] = 0.1 * std::sqrt(1.0 + k);
  lsq::add_product<Rows, Cols, Depth, Sign>(narrow.data(), ld, X.data(), Rows, Y.data(), Cols);
  lsq::add_product_wide<Rows, Cols, Depth, Sign>(wide.data(), ld, X.data(), Rows, Y.data(), Cols);
  CHECK(std::equal(narrow.begin(), narrow.end(), wide.begin()));
}

TEST_CASE("the wide block products give the narrow ones' bits", "[lsq][terms]") {
  if (!lsq::kWideProducts) {
    WARN("skipped: this processor has no AVX2, the assembly uses add_product alone");
    return;
  }
  check_wide_product_bits<9, 9, 3, -1>();  // BAL camera pair in the Schur complement
  check_wide_product_bits<6, 6, 2, 1>();   // photo orientation, image observation
  check_wide_product_bits<6, 9, 3, 1>();
  check_wide_product_bits<7, 10, 2, -1>();
}
