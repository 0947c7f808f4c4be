// `alidade explain` on the calibration example (examples/calibration): the
// observation's printed statistics against result.json read independently
// (nlohmann::json), its observed values against the project, its
// design-matrix row against central differences of the model through the
// lsq problem, the external reliability against a full re-adjustment with
// the bias planted, and a parameter's normal-diagonal contributions against
// the observation kinds that can determine it and against its sigma.
#include "alidade/io/project/project_parser.hpp"
#include "alidade/io/report/explanation_text.hpp"
#include "alidade/io/report/result_json.hpp"
#include "alidade/io/report/stored_explanation.hpp"
#include "alidade/models/pipeline/adjust_block.hpp"
#include "alidade/models/pipeline/adjusted_state.hpp"
#include "alidade/models/pipeline/normal_contributions.hpp"
#include "alidade/models/pipeline/observation_linearisation.hpp"

#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

using namespace alidade;
namespace fs = std::filesystem;

const std::string kProject = ALIDADE_SOURCE_DIR "/examples/calibration/calibration.adj";

models::AdjustOptions two_threads() {
  models::AdjustOptions options;
  options.project = kProject;
  options.threads = 2;
  return options;
}

struct Calibration {
  models::Block block;
  models::AdjustmentResult result;
  std::string result_path;
  nlohmann::json json;
};

const Calibration& calibration() {
  static const Calibration adjusted = [] {
    Calibration c;
    c.block = io::parse_project(kProject);
    c.result = models::adjust_block(c.block, two_threads());
    const fs::path dir =
        fs::temp_directory_path() / ("alidade-explain-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    c.result_path = (dir / "result.json").string();
    std::ofstream out(c.result_path);
    io::write_result_json(c.result, out);
    out.close();
    std::ifstream in(c.result_path);
    c.json = nlohmann::json::parse(in);
    return c;
  }();
  return adjusted;
}

const nlohmann::json& json_observation(const models::ObservationKey& key) {
  for (const nlohmann::json& o : calibration().json["observations"])
    if (o["kind"] == key.kind && o["photo"] == key.photo && o["point"] == key.point) return o;
  FAIL("result.json lists no " << key.kind << " " << key.photo << " " << key.point);
  throw std::logic_error("unreachable");
}

// The first image observation of photo f1s1_01, by the project's records.
models::ObservationKey first_image_key() {
  const models::Block& block = calibration().block;
  for (const models::ImageObservation& image : block.images)
    if (block.photos[image.photo].id == "f1s1_01" &&
        block.points[image.point].kind != models::PointKind::check)
      return {"image", "f1s1_01", block.points[image.point].id};
  FAIL("photo f1s1_01 has no image observation");
  throw std::logic_error("unreachable");
}

// The numbers of the statistics table's line for `component`.
std::vector<double> printed_row(const std::string& text, const std::string& component) {
  std::istringstream lines(text);
  std::string line;
  bool in_table = false;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string first;
    words >> first;
    if (first == "row") in_table = true;
    if (in_table && first == component) {
      std::vector<double> numbers;
      for (double x; words >> x;) numbers.push_back(x);
      return numbers;
    }
  }
  FAIL("no statistics line for " << component << " in\n" << text);
  throw std::logic_error("unreachable");
}

// Central difference of the residual rows of observation `id` in parameter
// `k`, with step h.
Eigen::VectorXd central_difference(const lsq::Problem& problem, lsq::ObservationId id,
                                   std::int64_t k, double h) {
  Eigen::VectorXd values = problem.all_values();
  const int m = problem.residual_size(id);
  Eigen::VectorXd plus(m), minus(m);
  values(k) += h;
  REQUIRE(problem.evaluate(id, values.data(), plus.data(), nullptr));
  values(k) -= 2 * h;
  REQUIRE(problem.evaluate(id, values.data(), minus.data(), nullptr));
  return (plus - minus) / (2 * h);
}

// The step for a column whose largest derivative is `column_max`: 1e-7
// relative to the value, so that the truncation error h^2 |f'''| / 6 is far
// below rounding, but at least large enough to change the residual by 1e-9
// (m or rad), so that the rounding eps |v| / h of the difference quotient
// stays near 1e-8 of the derivative for small derivatives too (the Brown
// coefficients at zero, the vertical velocity of the sync column).
double step(double value, double column_max) {
  return std::max(1e-7 * std::max(1.0, std::abs(value)), 1e-9 / std::max(column_max, 1e-300));
}

void check_design_row(const models::RebuiltAdjustment& rebuilt,
                      const models::ObservationLinearisation& lin) {
  const lsq::Problem& problem = rebuilt.built.problem;
  std::size_t column = 0;
  for (const lsq::BlockId b : problem.observation_blocks(lin.id)) {
    if (!rebuilt.built.reported[b]) continue;  // not in result.json, not printed
    for (int c = 0; c < problem.block_size(b); ++c, ++column) {
      REQUIRE(lin.columns[column].parameter == problem.component_name(b, c));
      const std::vector<double>& analytic_column = lin.columns[column].per_row;
      double column_max = 0;
      for (const double a : analytic_column) column_max = std::max(column_max, std::abs(a));
      const std::int64_t k = problem.offset(b) + c;
      const Eigen::VectorXd numeric =
          central_difference(problem, lin.id, k, step(problem.all_values()(k), column_max));
      for (Eigen::Index r = 0; r < numeric.size(); ++r) {
        const double analytic = analytic_column[static_cast<std::size_t>(r)];
        INFO(lin.columns[column].parameter << " row " << r << ": analytic " << analytic
                                           << ", central difference " << numeric(r));
        // 1e-6 relative (rounding of the difference quotient is near 1e-8),
        // and 1e-6 of the column's largest entry for entries far below it
        // (zero analytically, or the vertical velocity of a level flight).
        CHECK(std::abs(analytic - numeric(r)) <= 1e-6 * (std::abs(analytic) + column_max));
      }
    }
  }
  CHECK(column == lin.columns.size());
}

// Printed statistics equal result.json's (9 significant digits printed for
// residual, sigma, weight and MDB, 6 for r and w).
void check_printed_statistics(const std::string& text, const models::ObservationLinearisation& lin,
                              const nlohmann::json& stored) {
  for (std::size_t r = 0; r < lin.components.size(); ++r) {
    INFO(lin.components[r] << "\n" << text);
    const std::vector<double> row = printed_row(text, lin.components[r]);
    REQUIRE(row.size() == 8);  // observed computed v sigma p r w MDB
    const double sigma = stored["sigma"][r];
    const double weight = stored["weight"].get<double>() / (sigma * sigma);
    CHECK(row[2] == Approx(stored["residual"][r].get<double>()).epsilon(1e-8));
    CHECK(row[3] == Approx(sigma).epsilon(1e-8));
    CHECK(row[4] == Approx(weight).epsilon(1e-8));
    CHECK(row[5] == Approx(stored["redundancy"][r].get<double>()).epsilon(1e-5).margin(1e-6));
    CHECK(row[6] == Approx(stored["w"][r].get<double>()).epsilon(1e-5).margin(1e-6));
    CHECK(row[7] == Approx(stored["mdb"][r].get<double>()).epsilon(1e-8));
    // The model re-evaluated at the adjusted values gives result.json's residual
    // (to 1e-6 of its sigma: the values are stored with 17 digits).
    CHECK(std::abs(lin.residual(static_cast<Eigen::Index>(r)) -
                   stored["residual"][r].get<double>()) <= 1e-6 * sigma);
  }
}

Eigen::VectorXd project_observed(const models::ObservationKey& key) {
  const models::Block& block = calibration().block;
  for (std::size_t i = 0; i < block.photos.size(); ++i) {
    if (block.photos[i].id != key.photo) continue;
    if (key.kind == "gps")
      for (const auto& g : block.gps)
        if (g.photo == int(i)) return g.position_m;
    if (key.kind == "imu")
      for (const auto& u : block.imu)
        if (u.photo == int(i)) return u.rph_rad;
    if (key.kind == "image")
      for (const auto& m : block.images)
        if (m.photo == int(i) && block.points[m.point].id == key.point) return m.xy_m;
  }
  FAIL("no such observation in the project");
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("explain: an image, a GPS and an IMU observation of the calibration example",
          "[system][explain]") {
  const io::StoredExplanationInput input = io::read_explanation_input(calibration().result_path);
  const models::RebuiltAdjustment rebuilt =
      models::rebuild_adjustment(calibration().block, input.state);
  for (const models::ObservationKey& key :
       {first_image_key(), models::ObservationKey{"gps", "f1s1_01", ""},
        models::ObservationKey{"imu", "f1s1_01", ""}}) {
    INFO(key.kind << " " << key.photo << " " << key.point);
    const auto id = models::find_observation(rebuilt, key);
    REQUIRE(id);
    const models::ObservationLinearisation lin = models::linearise_observation(rebuilt, *id);
    const std::string text =
        io::observation_explanation_text(lin, input.observations.at(key), input, {});
    check_printed_statistics(text, lin, json_observation(key));
    const Eigen::VectorXd observed = project_observed(key);
    for (std::size_t r = 0; r < lin.components.size(); ++r)
      CHECK(lin.observed(Eigen::Index(r)) == observed(Eigen::Index(r)));  // all components observed
    check_design_row(rebuilt, lin);
  }
}

TEST_CASE("explain: the external reliability equals a re-adjustment with the bias planted",
          "[system][explain]") {
  const io::StoredExplanationInput input = io::read_explanation_input(calibration().result_path);
  const models::ObservationKey key{"gps", "f1s1_01", ""};
  const int row = 2;  // Z
  const double mdb = input.observations.at(key).mdb[row];
  const std::vector<models::ParameterEffect> effects =
      models::bias_effect_on_auxiliary(calibration().block, input.state, key, row, mdb);
  REQUIRE(effects.size() == 17);  // c x0 y0, lever, boresight, 8 heading rates

  models::Block biased = calibration().block;
  for (std::size_t i = 0; i < biased.gps.size(); ++i)
    if (biased.photos[biased.gps[i].photo].id == key.photo) biased.gps[i].position_m(row) += mdb;
  const models::AdjustmentResult readjusted = models::adjust_block(biased, two_threads());
  REQUIRE(readjusted.summary.converged());
  for (const models::ParameterEffect& effect : effects) {
    const auto find = [&effect](const models::AdjustmentResult& result) {
      for (const auto& p : result.parameters)
        if (p.name == effect.parameter) return p;
      FAIL("no parameter " << effect.parameter);
      throw std::logic_error("unreachable");
    };
    const auto before = find(calibration().result), after = find(readjusted);
    INFO(effect.parameter << ": linear effect " << effect.effect << ", re-adjusted "
                          << after.value - before.value << ", sigma " << before.sigma);
    // Both adjustments converge to 1e-4 of a sigma; the nonlinearity of a
    // bias of one MDB (0.4 m on a 1 km flying height) changes the effect by
    // far less than 1 % of a sigma.
    CHECK(std::abs(effect.effect - (after.value - before.value)) <= 0.01 * before.sigma);
  }
}

TEST_CASE(
    "explain: a parameter's normal-diagonal contributions come from the observations "
    "that can determine it",
    "[system][explain]") {
  const io::StoredExplanationInput input = io::read_explanation_input(calibration().result_path);
  const models::RebuiltAdjustment rebuilt =
      models::rebuild_adjustment(calibration().block, input.state);
  // Only GPS observations see the lever arm, only image observations the
  // principal distance (their models' parameter blocks).
  const std::vector<std::pair<std::string, std::string>> determined_by = {
      {"mount.m1.lever.z", "gps"}, {"camera.cam.c", "image"}};
  for (const auto& [name, kind] : determined_by) {
    INFO(name);
    const models::NormalDiagonal diagonal =
        models::normal_diagonal_contributions(rebuilt, name, input.file, 10);
    REQUIRE(diagonal.largest.size() == 10);
    double shares = 0;
    for (const models::NormalContribution& contribution : diagonal.largest) {
      CHECK(contribution.observation.kind == kind);
      shares += contribution.share;
    }
    CHECK(shares <= 1.0 + 1e-12);
    // Q_jj >= 1 / N_jj (the inverse of a positive definite matrix has a
    // diagonal no smaller than the inverse diagonal), so sigma >= sigma0 / sqrt(N_jj).
    CHECK(input.parameters.at(name).sigma >= input.sigma0 / std::sqrt(diagonal.total));
  }
}
