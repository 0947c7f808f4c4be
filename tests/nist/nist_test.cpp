// System test: the NIST StRD problems of lower and average difficulty,
// solved from both start points, agree with the certified values to at
// least 6 significant digits and with the certified standard deviations to
// at least 4 (the targets of the StRD literature for double precision; the
// standard deviations test the chain residuals -> sigma0 -> cofactors),
// except where double precision cannot represent that many, see below.
// Skips with a warning where the shared data are absent.
#include "alidade/nist/nist_dataset.hpp"
#include "alidade/nist/nist_functions.hpp"
#include "alidade/nist/nist_runner.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

namespace {

constexpr double kMinLreValues = 6;
constexpr double kMinLreSds = 4;

// Digits of sigma0 (hence of every standard deviation) that double
// precision can carry. Rounding the responses to doubles and evaluating f
// in doubles perturbs the residuals by some delta with
// ||delta|| <= eps * ||response||, which moves v^T v by at most
// 2 ||v|| ||delta|| and sigma0 by at most ||delta|| / ||v|| relative.
// Only Lanczos1, whose certified RSS (1.4e-25) is at the rounding level of
// its data, has fewer than 4 such digits (2.6); every other problem has 9 or
// more, so the limit changes nothing there.
double representable_lre_sds(const alidade::nist::NistDataset& dataset) {
  const auto function = alidade::nist::nist_function(dataset.name);
  double square_sum = 0;
  for (double y : dataset.y) square_sum += std::pow(function->response(y), 2);
  const double delta = std::numeric_limits<double>::epsilon() * std::sqrt(square_sum);
  return -std::log10(delta / std::sqrt(dataset.residual_sum_of_squares));
}

// Runs the engine does not yet solve. From start 1 MGH17's path reaches
// b4 = b5, where its two exponentials coincide and b2, b3 are determined only
// as a sum; the adjustment stagnates there. Such a run must say that it
// failed rather than print wrong digits; when it is solved, this check fails
// and the run leaves the list.
bool known_unsolved(std::string_view name, int start) {
  return name == "MGH17" && start == 1;
}

}  // namespace

TEST_CASE("StRD: lower and average difficulty problems reach the certified digits") {
  const auto dir = std::filesystem::path(ALIDADE_SHARED_DATA_DIR) / "nist";
  if (!std::filesystem::is_directory(dir)) {
    WARN("skipped: " << dir << " is absent");
    return;
  }
  const auto options = alidade::nist::nist_solver_options();
  int tested = 0;
  for (std::string_view name : alidade::nist::nist_function_names()) {
    const auto dataset = alidade::nist::read_nist_dataset(dir / (std::string(name) + ".dat"));
    if (dataset.difficulty == alidade::nist::NistDifficulty::higher) continue;
    const double min_lre_sds = std::min(kMinLreSds, representable_lre_sds(dataset));
    for (int start : {1, 2}) {
      const auto run = alidade::nist::run_nist(dataset, start, options);
      ++tested;
      INFO(name << " start " << start << ": " << run.summary.iterations << " iterations, "
                << run.summary.message);
      if (known_unsolved(name, start)) {
        CHECK_FALSE(run.ok());
        continue;
      }
      CHECK(run.ok());
      if (!run.ok()) continue;
      CHECK(run.lre_values >= kMinLreValues);
      CHECK(run.lre_sds >= min_lre_sds);
    }
  }
  CHECK(tested == 38);  // 19 problems of lower and average difficulty, two starts each
}

// Issue target of the whole StRD suite: at least 50 of the 54 runs reach
// LRE 6 in the parameters and 4 in the standard deviations (the bench prints
// the same count), and every run that reports convergence has the digits. The runs that miss it
// today are Lanczos1 from both starts (its data's rounding, above), MGH17 from start 1 (b4 = b5)
// and BoxBOD from start 1, whose path reaches the plateau b2 -> infinity.
TEST_CASE("StRD: at least 50 of the 54 runs reach the certified digits") {
  const auto dir = std::filesystem::path(ALIDADE_SHARED_DATA_DIR) / "nist";
  if (!std::filesystem::is_directory(dir)) {
    WARN("skipped: " << dir << " is absent");
    return;
  }
  const auto options = alidade::nist::nist_solver_options();
  int runs = 0, on_target = 0;
  for (std::string_view name : alidade::nist::nist_function_names()) {
    const auto dataset = alidade::nist::read_nist_dataset(dir / (std::string(name) + ".dat"));
    for (int start : {1, 2}) {
      const auto run = alidade::nist::run_nist(dataset, start, options);
      ++runs;
      const bool good = run.ok() && run.lre_values >= kMinLreValues && run.lre_sds >= kMinLreSds;
      on_target += good;
      // A run that did not reach the minimum must say so, not print wrong digits.
      INFO(name << " start " << start << ": " << run.summary.message);
      CHECK((!run.ok() || run.lre_values >= kMinLreValues));
      if (!good) UNSCOPED_INFO(name << " start " << start << " misses: " << run.summary.message);
    }
  }
  CHECK(runs == 54);
  CHECK(on_target >= 50);
}
