// Null space by pivot candidates and subspace iteration; see rank_deficiency.hpp.
#include "alidade/lsq/detail/rank_deficiency.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <algorithm>
#include <random>

namespace alidade::lsq {

std::vector<Eigen::VectorXd> null_space(const BlockSparseMatrix& S, const LinearSolver& solver,
                                        double rank_tolerance) {
  const int n = S.scalar_size();
  if (n == 0) return {};
  // Candidates: pivots that are small, though not necessarily tiny.
  constexpr double kCandidatePivot = 1e-4;
  constexpr int kExtraVectors = 4;
  constexpr int kMaxCandidates = 64;
  constexpr int kIterations = 3;
  const auto pivots = solver.equilibrated_pivots(S);
  std::vector<int> order(n);
  for (int j = 0; j < n; ++j) order[j] = j;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return pivots[a] < pivots[b]; });
  std::vector<int> candidates;
  for (int j : order)
    if (pivots[j] < kCandidatePivot && static_cast<int>(candidates.size()) < kMaxCandidates)
      candidates.push_back(j);
  if (candidates.empty()) return {};

  Eigen::VectorXd D(n);
  for (int j = 0; j < n; ++j) D[j] = std::max(S.coefficient(j, j), 1e-300);
  const int k = std::min(n, static_cast<int>(candidates.size()) + kExtraVectors);
  Eigen::MatrixXd X(n, k);
  std::mt19937 rng(12345);
  std::normal_distribution<double> gauss;
  for (int c = 0; c < k; ++c) {
    if (c < static_cast<int>(candidates.size())) {
      X.col(c) = solver.null_vector(candidates[c]);
    } else {
      for (int i = 0; i < n; ++i) X(i, c) = gauss(rng) / std::sqrt(D[i]);
    }
  }
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    for (int c = 0; c < k; ++c) {
      Eigen::VectorXd y = D.cwiseProduct(X.col(c));
      solver.solve(y);
      X.col(c) = y;
    }
    // Orthonormalise in the D-metric: QR of D^1/2 X.
    const Eigen::MatrixXd scaled = D.cwiseSqrt().asDiagonal() * X;
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(scaled);
    X = D.cwiseSqrt().cwiseInverse().asDiagonal() *
        (qr.householderQ() * Eigen::MatrixXd::Identity(n, k));
  }
  Eigen::MatrixXd SX(n, k);
  for (int c = 0; c < k; ++c) SX.col(c) = S.multiply(X.col(c));
  Eigen::MatrixXd A = X.transpose() * SX;
  Eigen::MatrixXd B = X.transpose() * D.asDiagonal() * X;
  A = 0.5 * (A + A.transpose());
  B = 0.5 * (B + B.transpose());
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ritz(A, B);
  std::vector<Eigen::VectorXd> basis;
  for (int c = 0; c < k; ++c)
    if (ritz.eigenvalues()[c] < rank_tolerance) basis.push_back(X * ritz.eigenvectors().col(c));
  return basis;
}

}  // namespace alidade::lsq
