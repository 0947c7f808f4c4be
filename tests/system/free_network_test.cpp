// Free networks (`datum free`, docs/adjustment.md "Free networks") on a
// close-range block of image observations only (close_range_block.hpp):
//  - the datum-invariant results (sigma0, residuals, the camera calibration
//    and its sigmas) are the same whether the datum is held by `fix` (one
//    photo and one coordinate of another), by `datum free`, or by tightly
//    weighted pseudo-observations of the same components;
//  - the covariance under `datum free` is the dense inner-constraint
//    cofactor matrix computed here from the normal matrix by an eigen
//    decomposition (its 7 null vectors found numerically, not from
//    alidade's similarity directions); its S-transformation to a datum of
//    one fixed photo and one coordinate equals alidade's fixed-datum
//    covariance, and its trace over the chosen points is the smallest of
//    several datums.
#include "alidade/models/free_network.hpp"
#include "alidade/models/pipeline/adjust_block.hpp"
#include "alidade/models/problem_builder.hpp"
#include "system/close_range_block.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <catch2/catch.hpp>

#include <map>

using namespace alidade;
using namespace alidade::models;

namespace {

AdjustmentResult adjusted(const Block& block) {
  AdjustOptions options;
  options.threads = 2;
  AdjustmentResult result = adjust_block(block, options);
  INFO(result.summary.message);
  REQUIRE(result.summary.converged());
  return result;
}

std::map<std::string, ParameterResult> parameters_by_name(const AdjustmentResult& result) {
  std::map<std::string, ParameterResult> out;
  for (const ParameterResult& p : result.parameters) out.emplace(p.name, p);
  return out;
}

// Dense normal matrix N = A^T P A over every component of the photos and
// points (camera fixed), in the layout of Problem::all_values() restricted
// to those blocks, from the observation models' Jacobians.
struct DenseNormals {
  Eigen::MatrixXd N;
  std::vector<std::string> names;     // per column
  std::map<lsq::BlockId, int> first;  // per photo/point block: its first column
};

DenseNormals dense_normals(const BlockProblem& built) {
  const lsq::Problem& problem = built.problem;
  DenseNormals out;
  int n = 0;
  for (const auto* list : {&built.photo, &built.point})
    for (const lsq::BlockId b : *list) {
      out.first[b] = n;
      for (int c = 0; c < problem.block_size(b); ++c)
        out.names.push_back(problem.component_name(b, c));
      n += problem.block_size(b);
    }
  out.N = Eigen::MatrixXd::Zero(n, n);
  for (lsq::ObservationId i = 0; i < problem.observation_count(); ++i) {
    const int m = problem.residual_size(i);
    const auto blocks = problem.observation_blocks(i);
    std::vector<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J;
    std::vector<double*> pointers;
    for (const lsq::BlockId b : blocks) J.emplace_back(m, problem.block_size(b));
    for (auto& j : J) pointers.push_back(j.data());
    Eigen::VectorXd r(m);
    REQUIRE(problem.evaluate(i, r.data(), pointers.data()));
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, n);
    for (std::size_t k = 0; k < blocks.size(); ++k)
      if (out.first.count(blocks[k]))
        A.middleCols(out.first[blocks[k]], J[k].cols()) = problem.whitening(i) * J[k];
    out.N += A.transpose() * A;
  }
  return out;
}

// The datum S-transformation S = I - G (E^T G)^-1 E^T for constraint rows E^T.
Eigen::MatrixXd s_transformation(const Eigen::MatrixXd& G, const Eigen::MatrixXd& E) {
  return Eigen::MatrixXd::Identity(G.rows(), G.rows()) -
         G * (E.transpose() * G).partialPivLu().solve(E.transpose());
}

// E selecting the named columns (fixed datum) or W G (inner constraints).
Eigen::MatrixXd selection(const DenseNormals& dense, const std::vector<std::string>& names) {
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(dense.names.size(), names.size());
  for (std::size_t k = 0; k < names.size(); ++k) {
    const auto at = std::find(dense.names.begin(), dense.names.end(), names[k]);
    REQUIRE(at != dense.names.end());
    E(at - dense.names.begin(), static_cast<Eigen::Index>(k)) = 1.0;
  }
  return E;
}

Eigen::MatrixXd inner_constraint_rows(const DenseNormals& dense, const Eigen::MatrixXd& G,
                                      const std::string& prefix_or_all) {
  Eigen::MatrixXd WG = G;
  for (std::size_t i = 0; i < dense.names.size(); ++i)
    if (prefix_or_all != "all" && dense.names[i].rfind(prefix_or_all, 0) != 0)
      WG.row(static_cast<Eigen::Index>(i)).setZero();
  return WG;
}

double point_trace(const DenseNormals& dense, const Eigen::MatrixXd& Q) {
  double trace = 0;
  for (std::size_t i = 0; i < dense.names.size(); ++i)
    if (dense.names[i].rfind("point.", 0) == 0) trace += Q(i, i);
  return trace;
}

// Relative agreement of alidade's sigmas with sigma0 sqrt(diag Q): the
// dense pseudo-inverse of a normal matrix of condition ~1e10 carries about
// 6 correct digits, the sparse cofactors more.
constexpr double kSigmaAgreement = 1e-5;

void check_sigmas(const AdjustmentResult& result, const DenseNormals& dense,
                  const Eigen::MatrixXd& Q) {
  const auto by_name = parameters_by_name(result);
  const double s0 = result.summary.sigma0;
  for (std::size_t i = 0; i < dense.names.size(); ++i) {
    INFO(dense.names[i]);
    const double expected = s0 * std::sqrt(std::max(Q(i, i), 0.0));
    CHECK(by_name.at(dense.names[i]).sigma ==
          Approx(expected).epsilon(kSigmaAgreement).margin(1e-12));
  }
}

}  // namespace

TEST_CASE("free network: a fixed photo and coordinate, datum free and tight priors agree",
          "[system][datum]") {
  const Block block = testing::close_range_block(/*self_calibration=*/true);
  Block fixed = block;
  fixed.fixes = {{"photo.P2", {}}, {"photo.P6.Y", {}}};
  Block free = block;
  free.free_network.free = true;
  Block weighted = block;
  for (const char* c : {"X", "Y", "Z"})
    weighted.estimates.push_back({std::string("photo.P2.") + c, 1e-6, {}});
  for (const char* c : {"omega", "phi", "kappa"})
    weighted.estimates.push_back({std::string("photo.P2.") + c, 1e-8, {}});
  weighted.estimates.push_back({"photo.P6.Y", 1e-6, {}});

  const AdjustmentResult r_fixed = adjusted(fixed);
  const AdjustmentResult r_free = adjusted(free);
  const AdjustmentResult r_weighted = adjusted(weighted);
  CHECK(r_fixed.datum == "fixed");
  CHECK(r_free.datum == "free");
  CHECK(r_weighted.datum == "weighted");
  // The model fits: sigma0 near 1 (redundancy 640 - 158 - 3 + 7... a few hundred).
  CHECK(r_fixed.summary.sigma0 == Approx(1.0).margin(0.1));

  for (const AdjustmentResult* other : {&r_free, &r_weighted}) {
    // v^T P v is stationary at the solution: the convergence tolerance
    // (corrections below 1e-4 sigma) leaves it exact to ~1e-8 relative.
    CHECK(other->summary.redundancy == r_fixed.summary.redundancy);
    CHECK(other->summary.sigma0 == Approx(r_fixed.summary.sigma0).epsilon(1e-7));
    // Residuals agree to a thousandth of the image sigma (corrections of at
    // most 1e-4 sigma move them by about that much).
    REQUIRE(other->observations.size() == r_fixed.observations.size());
    double largest = 0;
    for (std::size_t k = 0; k < r_fixed.observations.size(); ++k)
      for (std::size_t c = 0; c < r_fixed.observations[k].residual.size(); ++c)
        largest = std::max(largest, std::abs(other->observations[k].residual[c] -
                                             r_fixed.observations[k].residual[c]));
    CHECK(largest < 1e-3 * testing::kCloseRangeImageSigma_m);
    // The camera and its sigmas are datum-invariant: values within a
    // thousandth of their sigma, sigmas to 1e-5 relative (the cofactors are
    // evaluated at states that differ by those corrections).
    const auto a = parameters_by_name(r_fixed), b = parameters_by_name(*other);
    for (const char* name : {"camera.cam.c", "camera.cam.x0", "camera.cam.y0"}) {
      INFO(name);
      CHECK(b.at(name).value == Approx(a.at(name).value).margin(1e-3 * a.at(name).sigma));
      CHECK(b.at(name).sigma == Approx(a.at(name).sigma).epsilon(1e-5));
    }
  }
}

TEST_CASE("free network: inner-constraint covariance, S-transformation and minimum trace",
          "[system][datum]") {
  Block free = testing::close_range_block(/*self_calibration=*/false);
  free.free_network.free = true;
  const AdjustmentResult r_free = adjusted(free);

  // The same state in the datum of a fixed photo and one coordinate.
  Block at_solution = r_free.block;
  at_solution.free_network = {};
  at_solution.fixes = {{"photo.P2", {}}, {"photo.P6.Y", {}}};
  const AdjustmentResult r_fixed = adjusted(at_solution);
  CHECK(r_fixed.summary.sigma0 == Approx(r_free.summary.sigma0).epsilon(1e-7));

  Block no_datum = r_free.block;
  no_datum.free_network = {};
  const BlockProblem built = build_problem(no_datum);
  const DenseNormals dense = dense_normals(built);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(dense.N);
  const Eigen::VectorXd& lambda = eigen.eigenvalues();
  const double largest = lambda.maxCoeff();
  // Exactly 7 null directions: the 7th eigenvalue at rounding, the 8th not.
  CHECK(lambda[6] < 1e-12 * largest);
  CHECK(lambda[7] > 1e-10 * largest);
  const Eigen::Index n = lambda.size();
  const Eigen::MatrixXd G0 = eigen.eigenvectors().leftCols(7);
  const Eigen::MatrixXd V = eigen.eigenvectors().rightCols(n - 7);
  const Eigen::MatrixXd Q_plus = V * lambda.tail(n - 7).cwiseInverse().asDiagonal() * V.transpose();

  // alidade's similarity directions span the null space: N G = 0.
  Block with_datum = r_free.block;
  const BlockProblem built_free = build_problem(with_datum);
  const Eigen::MatrixXd G_full = datum_directions(built_free);
  Eigen::MatrixXd G(dense.names.size(), 7);
  for (const auto& [block, column] : dense.first)
    G.middleRows(column, built.problem.block_size(block)) =
        G_full.middleRows(built.problem.offset(block), built.problem.block_size(block));
  CHECK((dense.N * G).norm() < 1e-9 * dense.N.norm() * G.norm());

  // datum free points=all: Q_W = S Q+ S^T with the inner constraints G^T W.
  const Eigen::MatrixXd S_points = s_transformation(G0, inner_constraint_rows(dense, G0, "point."));
  const Eigen::MatrixXd Q_points = S_points * Q_plus * S_points.transpose();
  check_sigmas(r_free, dense, Q_points);

  // Its S-transformation to photo P2 and P6.Y fixed is the fixed-datum covariance.
  const std::vector<std::string> held = {"photo.P2.X",     "photo.P2.Y",   "photo.P2.Z",
                                         "photo.P2.omega", "photo.P2.phi", "photo.P2.kappa",
                                         "photo.P6.Y"};
  const Eigen::MatrixXd S_fixed = s_transformation(G0, selection(dense, held));
  const Eigen::MatrixXd Q_fixed = S_fixed * Q_points * S_fixed.transpose();
  check_sigmas(r_fixed, dense, Q_fixed);

  // The trace over the points is the smallest: alidade's equals Q_W's, and
  // every other datum gives more.
  double alidade_trace = 0;
  for (const ParameterResult& p : r_free.parameters)
    if (p.name.rfind("point.", 0) == 0) alidade_trace += p.sigma * p.sigma;
  alidade_trace /= r_free.summary.sigma0 * r_free.summary.sigma0;
  const double minimum = point_trace(dense, Q_points);
  CHECK(alidade_trace == Approx(minimum).epsilon(kSigmaAgreement));
  const Eigen::MatrixXd S_other = s_transformation(
      G0, selection(dense, {"photo.P0.X", "photo.P0.Y", "photo.P0.Z", "photo.P0.omega",
                            "photo.P0.phi", "photo.P0.kappa", "photo.P4.X"}));
  const Eigen::MatrixXd S_all = s_transformation(G0, inner_constraint_rows(dense, G0, "all"));
  for (const Eigen::MatrixXd* S : {&S_fixed, &S_other, &S_all}) {
    const double trace = point_trace(dense, *S * Q_points * S->transpose());
    CHECK(trace > minimum * (1 + 1e-6));
  }
}

TEST_CASE("free network: points=ID,... takes the minimum trace over the listed points",
          "[system][datum]") {
  Block free = testing::close_range_block(/*self_calibration=*/false);
  free.free_network.free = true;
  for (int q = 0; q < 10; ++q)
    free.free_network.points.push_back(std::string("p").append(std::to_string(q)));
  const AdjustmentResult r_free = adjusted(free);
  CHECK(r_free.datum_detail.find("p0, p1") != std::string::npos);

  Block no_datum = r_free.block;
  no_datum.free_network = {};
  const BlockProblem built = build_problem(no_datum);
  const DenseNormals dense = dense_normals(built);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(dense.N);
  const Eigen::Index n = eigen.eigenvalues().size();
  const Eigen::MatrixXd G0 = eigen.eigenvectors().leftCols(7);
  const Eigen::MatrixXd V = eigen.eigenvectors().rightCols(n - 7);
  const Eigen::MatrixXd Q_plus =
      V * eigen.eigenvalues().tail(n - 7).cwiseInverse().asDiagonal() * V.transpose();
  Eigen::MatrixXd WG = G0;
  for (std::size_t i = 0; i < dense.names.size(); ++i) {
    bool listed = false;
    for (int q = 0; q < 10; ++q)
      listed = listed || dense.names[i].rfind("point.p" + std::to_string(q) + ".", 0) == 0;
    if (!listed) WG.row(static_cast<Eigen::Index>(i)).setZero();
  }
  const Eigen::MatrixXd S = s_transformation(G0, WG);
  check_sigmas(r_free, dense, S * Q_plus * S.transpose());
}

TEST_CASE("free network: a block without a datum names datum free and fix", "[system][datum]") {
  AdjustOptions options;
  options.threads = 2;
  const AdjustmentResult result =
      adjust_block(testing::close_range_block(/*self_calibration=*/false), options);
  CHECK(result.summary.termination == lsq::Termination::rank_deficient);
  CHECK_THAT(result.summary.message,
             Catch::Contains("datum free") && Catch::Contains("fix photo."));
  CHECK(result.datum == "none");
}
