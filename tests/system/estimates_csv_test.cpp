// eo.csv and points.csv (io/report/estimates_csv.hpp) read with a plain CSV
// reader hold the values of result.json's `parameters`, for an adjustment
// and for a direct georeferencing.
#include "alidade/io/report/estimates_csv.hpp"
#include "alidade/io/report/result_json.hpp"
#include "alidade/models/pipeline/adjust_block.hpp"
#include "alidade/models/pipeline/georeference_block.hpp"
#include "system/simulated_adjustment.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace alidade::testing {
namespace {

using Row = std::map<std::string, std::string>;

// A header line and comma-separated fields (no quoting: IDs hold no commas).
std::vector<Row> read_csv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream fields(line); std::getline(fields, line, ',');) header.push_back(line);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    Row row;
    std::stringstream fields(line);
    for (const std::string& column : header) std::getline(fields, row[column], ',');
    rows.push_back(row);
  }
  return rows;
}

// result.json's parameters by name: value and sigma.
std::map<std::string, std::pair<double, double>> json_parameters(
    const models::AdjustmentResult& result) {
  std::ostringstream out;
  io::write_result_json(result, out);
  std::map<std::string, std::pair<double, double>> parameters;
  const nlohmann::json document = nlohmann::json::parse(out.str());
  for (const auto& p : document["parameters"]) parameters[p["name"]] = {p["value"], p["sigma"]};
  return parameters;
}

void check_csv_against_json(const models::AdjustmentResult& result) {
  const auto parameters = json_parameters(result);
  std::ostringstream eo, points;
  io::write_eo_csv(result, eo);
  io::write_points_csv(result, points);
  const auto eo_rows = read_csv(eo.str());
  const auto point_rows = read_csv(points.str());
  REQUIRE(!eo_rows.empty());
  REQUIRE(!point_rows.empty());
  const double deg = 180 / std::numbers::pi;
  for (const Row& row : eo_rows)
    for (const char* c : {"X", "Y", "Z", "omega", "phi", "kappa"}) {
      const auto& [value, sigma] = parameters.at("photo." + row.at("photo") + "." + c);
      const double scale = std::string(c).size() == 1 ? 1 : deg;
      // 17 significant digits give the double back exactly; degrees are
      // the radians times 180/pi, one rounding.
      CHECK(std::stod(row.at(c)) == value * scale);
      CHECK(std::stod(row.at(std::string("sigma_") + c)) == sigma * scale);
    }
  for (const Row& row : point_rows)
    for (const char* c : {"X", "Y", "Z"}) {
      const auto& [value, sigma] = parameters.at("point." + row.at("point") + "." + c);
      CHECK(std::stod(row.at(c)) == value);
      CHECK(std::stod(row.at(std::string("sigma_") + c)) == sigma);
    }
  std::size_t photos = 0;
  for (const auto& [name, _] : parameters)
    photos += name.starts_with("photo.") && name.ends_with(".X");
  CHECK(eo_rows.size() == photos);
}

}  // namespace

TEST_CASE("eo.csv and points.csv hold result.json's values", "[system][csv]") {
  models::SimulationSpec spec = small_spec(3);
  spec.check_points = 5;
  models::Block block = models::simulate(spec).block;
  free_auxiliaries(block);
  SECTION("after an adjustment") {
    const models::AdjustmentResult result = models::adjust_block(block, {});
    REQUIRE(result.summary.converged());
    check_csv_against_json(result);
  }
  SECTION("after direct georeferencing") {
    check_csv_against_json(models::georeference_block(block, "p"));
  }
}

TEST_CASE("eo.csv and points.csv do not depend on the order of the parameters", "[system][csv]") {
  const models::Block block = models::simulate(small_spec(3)).block;
  const models::AdjustmentResult result = models::adjust_block(block, {});
  REQUIRE(result.summary.converged());
  // The entries in reverse: no block is where the photos' and points' order
  // would put it, so every one is found by its name.
  models::AdjustmentResult reversed = result;
  std::reverse(reversed.parameters.begin(), reversed.parameters.end());
  std::ostringstream eo, points, eo_reversed, points_reversed;
  io::write_eo_csv(result, eo);
  io::write_points_csv(result, points);
  io::write_eo_csv(reversed, eo_reversed);
  io::write_points_csv(reversed, points_reversed);
  const std::string eo_text = eo.str();
  CHECK(std::count(eo_text.begin(), eo_text.end(), '\n') > 1);
  CHECK(eo_reversed.str() == eo.str());
  CHECK(points_reversed.str() == points.str());
}

}  // namespace alidade::testing
