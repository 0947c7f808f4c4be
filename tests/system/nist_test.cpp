// System test: the NIST StRD problems of lower and average difficulty,
// solved from both start points, agree with the certified values to at
// least 6 significant digits and with the certified standard deviations to
// at least 4 (the targets of the StRD literature for double precision; the
// standard deviations test the chain residuals -> sigma0 -> cofactors).
// Skips with a warning where the shared data are absent.
#include "io/nist_dataset.hpp"
#include "io/nist_runner.hpp"
#include "models/nist_functions.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

namespace {

constexpr double kMinLreValues = 6;
constexpr double kMinLreSds = 4;

}  // namespace

TEST_CASE("nist: lower and average difficulty problems reach the certified digits") {
  const auto dir = std::filesystem::path(ALIDADE_SHARED_DATA_DIR) / "nist";
  if (!std::filesystem::is_directory(dir)) {
    WARN("skipped: " << dir << " is absent");
    return;
  }
  const auto options = alidade::io::nist_solver_options();
  int tested = 0;
  for (std::string_view name : alidade::models::nist_function_names()) {
    const auto dataset = alidade::io::read_nist_dataset(dir / (std::string(name) + ".dat"));
    if (dataset.difficulty == alidade::io::NistDifficulty::higher) continue;
    for (int start : {1, 2}) {
      const auto run = alidade::io::run_nist(dataset, start, options);
      ++tested;
      INFO(name << " start " << start << ": " << run.summary.iterations << " iterations, "
                << run.summary.message);
      CHECK(run.ok());
      if (!run.ok()) continue;
      CHECK(run.lre_values >= kMinLreValues);
      CHECK(run.lre_sds >= kMinLreSds);
    }
  }
  CHECK(tested == 38);  // 19 problems of lower and average difficulty, two starts each
}
