// Memory: the sparse paths never form a matrix of (unknowns x unknowns) or
// (observations x unknowns) size. A block of 1200 photos and ~4700 points has
// 21457 unknowns: its dense normal matrix alone would take 3.7 GB and its
// dense Jacobian over 20 GB, so a peak resident size far below that shows
// that neither is formed. CTest runs each test case in its own process, so
// the peak is this test's own.
#include "alidade/lsq/solver.hpp"
#include "lsq/pinhole_bundle.hpp"

#include <sys/resource.h>

#include <catch2/catch.hpp>

using namespace alidade;

namespace {

double peak_resident_megabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

void check_path(lsq::LinearSolverType path, lsq::Factorization factorization) {
  testing::PinholeBundleSpec spec;
  spec.strips = 20;
  spec.cameras_per_strip = 60;
  spec.points_x = 99;
  spec.points_y = 48;
  auto bundle = testing::make_pinhole_bundle(spec);
  const double unknowns = static_cast<double>(bundle.problem.unknown_count());
  REQUIRE(unknowns > 20000);
  lsq::SolverOptions options;
  options.linear_solver = path;
  options.factorization = factorization;
  options.max_iterations = 10;
  const auto summary = lsq::solve(bundle.problem, options);
  INFO(summary.message);
  REQUIRE(summary.converged());
  const double dense_normal_megabytes = unknowns * unknowns * 8.0 / (1024.0 * 1024.0);
  INFO("peak " << peak_resident_megabytes() << " MiB; a dense normal matrix would take "
               << dense_normal_megabytes << " MiB");
  // The sparse structure, observations and per-thread buffers take tens of
  // MiB; a bound of a tenth of the dense normal matrix leaves room for the
  // allocator and libraries while still failing if it were ever formed.
  CHECK(peak_resident_megabytes() < 0.1 * dense_normal_megabytes);
}

}  // namespace

TEST_CASE("the Schur path stays sparse on a large block", "[lsq][memory]") {
  check_path(lsq::LinearSolverType::sparse_schur, lsq::Factorization::tree);
}

TEST_CASE("the plain sparse path stays sparse on a large block", "[lsq][memory]") {
  check_path(lsq::LinearSolverType::sparse_plain, lsq::Factorization::tree);
}

TEST_CASE("the Schur path with CHOLMOD's factorisation stays sparse on a large block",
          "[lsq][memory]") {
  check_path(lsq::LinearSolverType::sparse_schur, lsq::Factorization::cholmod);
}

TEST_CASE("the plain sparse path with CHOLMOD's factorisation stays sparse on a large block",
          "[lsq][memory]") {
  check_path(lsq::LinearSolverType::sparse_plain, lsq::Factorization::cholmod);
}
