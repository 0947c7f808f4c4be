// The streaming result.json writer (io/report/result_json.cpp) against a
// reference: the same document built as an nlohmann tree, member by member
// from the AdjustmentResult, as docs/results.md lays it out. The streamed
// text, parsed by nlohmann, must equal the tree exactly (same keys in the
// same order, the same doubles bit for bit: both write the shortest text
// that reads back to the double), on a hand-built result with non-finite
// values, a robust and variance-component section and strings that need
// escaping, on a non-converged one, and on an adjusted simulated block.
#include "alidade/io/report/result_json.hpp"
#include "alidade/io/report/result_json_production.hpp"
#include "alidade/io/report/result_json_warnings.hpp"
#include "alidade/models/observations/observation_kind.hpp"
#include "alidade/models/pipeline/adjust_block.hpp"
#include "alidade/models/simulation/simulator.hpp"
#include "io/report/hand_built_result.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <span>
#include <sstream>
#include <string>
#include <vector>

using namespace alidade;

namespace {

using json = nlohmann::ordered_json;

json groups_json(const models::AdjustmentResult& result) {
  json groups = json::array();
  for (const auto& group : result.groups)
    groups.push_back({{"name", group.name},
                      {"count", group.count},
                      {"redundancy", group.redundancy},
                      {"variance_factor", group.variance_factor},
                      {"estimated_factor", group.estimated_factor},
                      {"factor_kept", group.factor_kept},
                      {"rms", group.rms}});
  return groups;
}

json parameters_json(const models::AdjustmentResult& result) {
  json parameters = json::array();
  for (const auto& parameter : result.parameters)
    parameters.push_back({{"name", parameter.name},
                          {"given", parameter.given},
                          {"value", parameter.value},
                          {"difference", parameter.difference},
                          {"sigma", parameter.sigma},
                          {"prior_sigma", parameter.prior_sigma},
                          {"state", models::parameter_state_name(parameter.state)},
                          {"auxiliary", parameter.auxiliary},
                          {"t_value", parameter.t_value}});
  return parameters;
}

// Names of the residual rows: "x", "y"; "X", "Y", "Z"; "roll", ... (observed only).
json component_names(models::ObservationKind kind, std::span<const int> components) {
  const models::ObservationKindInfo& info = models::describe(kind);
  json names = json::array();
  for (const int c : components) names.push_back(info.component_name(c));
  return names;
}

// What an observation entry names: its kind, photo, point and residual rows.
template <class Observation>
json observation_identity(const Observation& observation) {
  return {{"kind", models::observation_kind_name(observation.kind)},
          {"photo", observation.photo},
          {"point", observation.point},
          {"components", component_names(observation.kind, observation.components)}};
}

json observations_json(const models::AdjustmentResult& result) {
  json observations = json::array();
  for (const auto& observation : result.observations) {
    json entry = observation_identity(observation);
    entry.update({{"residual", observation.residual.to_vector()},
                  {"sigma", observation.sigma.to_vector()},
                  {"redundancy", observation.redundancy.to_vector()},
                  {"w", observation.w.to_vector()},
                  {"tau", observation.tau.to_vector()},
                  {"mdb", observation.mdb.to_vector()},
                  {"block_test", observation.block_test},
                  {"rejected", observation.rejected},
                  {"weight", observation.weight}});
    observations.push_back(std::move(entry));
  }
  return observations;
}

json robust_json(const models::AdjustmentResult& result) {
  const models::RobustResult& robust = result.robust;
  json downweighted = json::array();
  for (const auto& observation : robust.downweighted) {
    json entry = observation_identity(observation);
    entry.update({{"residual", observation.residual},
                  {"test", observation.test},
                  {"weight", observation.weight},
                  {"rejected", observation.rejected}});
    downweighted.push_back(std::move(entry));
  }
  return {{"function", models::robust_name(robust.function)},
          {"constant", robust.constant},
          {"rounds", robust.rounds},
          {"settled", robust.settled},
          {"largest_change", robust.largest_change},
          {"weights_in_final", robust.weights_in_final},
          {"downweighted", std::move(downweighted)}};
}

// vce=on only; null otherwise.
json variance_components_json(const models::AdjustmentResult& result) {
  const models::VarianceComponentResult& vce = result.variance_components;
  if (!vce.estimated) return nullptr;
  return {{"rounds", vce.rounds},
          {"settled", vce.settled},
          {"largest_change", vce.largest_change},
          {"minimum_redundancy", vce.minimum_redundancy},
          {"kept", vce.kept}};
}

json checkpoints_json(const models::AdjustmentResult& result) {
  json checkpoints = json::array();
  for (const auto& checkpoint : result.checkpoints) {
    json entry = {
        {"point", checkpoint.point},
        {"difference",
         {checkpoint.difference.x(), checkpoint.difference.y(), checkpoint.difference.z()}},
        {"rays", checkpoint.rays}};
    if (!checkpoint.failure.empty()) entry["failure"] = checkpoint.failure;
    if (checkpoint.predicted_sigma.allFinite())
      entry["predicted_sigma"] = {checkpoint.predicted_sigma.x(), checkpoint.predicted_sigma.y(),
                                  checkpoint.predicted_sigma.z()};
    checkpoints.push_back(std::move(entry));
  }
  return checkpoints;
}

json rejections_json(const models::AdjustmentResult& result) {
  json rejections = json::array();
  for (const auto& rejection : result.rejections)
    rejections.push_back({{"round", rejection.round},
                          {"kind", models::observation_kind_name(rejection.kind)},
                          {"photo", rejection.photo},
                          {"point", rejection.point},
                          {"w", rejection.w},
                          {"critical", rejection.critical}});
  return rejections;
}

json tests_json(const models::AdjustmentResult& result) {
  json tests = json::array();
  for (const auto& test : result.tests)
    tests.push_back({{"hypothesis", test.hypothesis},
                     {"parameters", test.parameters},
                     {"statistic", test.test.statistic},
                     {"critical", test.test.critical},
                     {"p_value", test.test.p_value},
                     {"rejected", test.test.rejected}});
  return tests;
}

json cofactors_json(const models::AdjustmentResult& result) {
  json matrix = json::array();
  for (Eigen::Index i = 0; i < result.auxiliary_cofactors.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < result.auxiliary_cofactors.cols(); ++j)
      row.push_back(result.auxiliary_cofactors(i, j));
    matrix.push_back(std::move(row));
  }
  return {{"names", result.auxiliary_names}, {"matrix", std::move(matrix)}};
}

json calibration_json(const models::Block& block) {
  if (!block.calibration) return nullptr;
  return {{"file", block.calibration->file},
          {"parameters", block.calibration->names},
          {"weighted", block.calibration->weighted}};
}

// The keys of the other sections come from their own tree functions
// (result_json_warnings.hpp, result_json_production.hpp), which the stream
// embeds as they are.
json reference_result_json(const models::AdjustmentResult& result) {
  json correlations = json::array();
  for (const auto& correlation : result.correlations)
    correlations.push_back({{"a", correlation.a}, {"b", correlation.b}, {"rho", correlation.rho}});
  const auto& test = result.global_test;
  json document = {{"format", "alidade-result/1"},
                   {"method", result.method},
                   {"project", result.project},
                   {"calibration", calibration_json(result.block)},
                   {"title", result.title},
                   {"converged", result.summary.converged()},
                   {"termination", lsq::termination_name(result.summary.termination)},
                   {"message", result.summary.message},
                   {"warnings", io::warnings_json(result)},
                   {"iterations", result.summary.iterations},
                   {"sigma0", result.summary.sigma0},
                   {"redundancy", result.summary.redundancy},
                   {"datum", {{"kind", result.datum}, {"detail", result.datum_detail}}},
                   {"global_test",
                    {{"statistic", test.statistic},
                     {"lower", test.lower},
                     {"upper", test.upper},
                     {"passed", test.passed}}},
                   {"groups", groups_json(result)},
                   {"parameters", parameters_json(result)},
                   {"correlations", std::move(correlations)},
                   {"observations", observations_json(result)},
                   {"checkpoints", checkpoints_json(result)},
                   {"rejections", rejections_json(result)},
                   {"rejection_check", io::rejection_check_json(result)},
                   {"robust", robust_json(result)},
                   {"variance_components", variance_components_json(result)},
                   {"tests", tests_json(result)},
                   {"auxiliary_cofactors", cofactors_json(result)}};
  io::add_production_keys(result, document);
  return document;
}

json streamed(const models::AdjustmentResult& result) {
  std::stringstream text;
  io::write_result_json(result, text);
  return json::parse(text);
}

// The hand-built result with what the plain one lacks: a non-finite
// number, a string with a quote, a backslash and control characters, a
// robust section with a down-weighted observation, variance components.
models::AdjustmentResult result_with_every_section() {
  models::AdjustmentResult result = test::hand_built_result();
  result.title = "block \"A\" \\ tab\tnewline\n\x01";
  if (!result.observations.empty()) {
    result.observations.front().mdb.front() = std::numeric_limits<double>::quiet_NaN();
    result.observations.front().w.back() = std::numeric_limits<double>::infinity();
  }
  result.robust.function = models::Robust::danish;
  result.robust.constant = 2.5;
  result.robust.rounds = 3;
  models::RobustObservation down;
  down.kind = models::ObservationKind::image;
  down.photo = "p1";
  down.point = "t7";
  down.components = {0, 1};
  down.residual = {1.5e-5, -2.25e-6};
  down.test = 4.75;
  down.weight = 0.125;
  result.robust.downweighted.push_back(down);
  result.variance_components.estimated = true;
  result.variance_components.rounds = 2;
  result.variance_components.kept = {"imu"};
  result.auxiliary_names = {"a", "b"};
  result.auxiliary_cofactors = Eigen::Matrix2d{{1.0 / 3.0, 0.1}, {0.1, 2.0}};
  models::CalibrationCarryOver calibration;
  calibration.file = "cal/result.json";
  calibration.names = {"camera.cam.c"};
  calibration.weighted = true;
  result.block.calibration = calibration;
  if (!result.checkpoints.empty())
    result.checkpoints.front().predicted_sigma = Eigen::Vector3d(0.1, 0.2, 0.3);
  return result;
}

}  // namespace

TEST_CASE("the streamed result.json equals the document tree of every section",
          "[io][result_json]") {
  const models::AdjustmentResult result = result_with_every_section();
  REQUIRE(!result.observations.empty());
  const json reference = reference_result_json(result);
  const json written = streamed(result);
  // Compared as text: the reference holds NaN (unequal to itself) where the
  // streamed document holds null, and dump() writes both as null.
  CHECK(written.dump() == reference.dump());
  CHECK(written["title"].get<std::string>() == result.title);
  CHECK(written["observations"][0]["mdb"][0].is_null());
}

TEST_CASE("the streamed result.json of a non-converged result equals its document tree",
          "[io][result_json]") {
  const models::AdjustmentResult result = test::non_converged();
  CHECK(streamed(result).dump() == reference_result_json(result).dump());
}

TEST_CASE("the streamed result.json of an adjusted block equals its document tree",
          "[io][result_json]") {
  models::SimulationSpec spec;
  spec.flights.front().strips = 2;
  spec.flights.front().photos_per_strip = 5;
  spec.check_points = 3;
  models::AdjustOptions options;
  options.project = "small.adj";
  options.threads = 1;
  const models::AdjustmentResult result =
      models::adjust_block(models::simulate(spec).block, options);
  REQUIRE(result.summary.converged());
  REQUIRE(result.observations.size() > 100);
  CHECK(streamed(result).dump() == reference_result_json(result).dump());
}

namespace {

// The entries of `full` (every observation listed) that --no-detail on the
// groups named `left_out` keeps: those of other groups, the rejected and the
// down-weighted ones.
json kept_entries(const json& full, const std::vector<std::string>& left_out_kinds) {
  json kept = json::array();
  for (const json& entry : full["observations"]) {
    const std::string kind = entry["kind"].get<std::string>();
    const bool in_left_out =
        std::find(left_out_kinds.begin(), left_out_kinds.end(), kind) != left_out_kinds.end();
    if (!in_left_out || entry["rejected"].get<bool>() || entry["weight"].get<double>() != 1)
      kept.push_back(entry);
  }
  return kept;
}

models::AdjustmentResult adjusted_small_block() {
  models::SimulationSpec spec;
  spec.flights.front().strips = 2;
  spec.flights.front().photos_per_strip = 5;
  models::AdjustOptions options;
  options.project = "small.adj";
  options.threads = 1;
  return models::adjust_block(models::simulate(spec).block, options);
}

}  // namespace

TEST_CASE("each observation record names the group of its kind", "[io][result_json]") {
  const models::AdjustmentResult result = adjusted_small_block();
  REQUIRE(result.summary.converged());
  for (const auto& observation : result.observations) {
    REQUIRE(observation.group >= 0);
    REQUIRE(static_cast<std::size_t>(observation.group) < result.groups.size());
    const std::string& group = result.groups[static_cast<std::size_t>(observation.group)].name;
    CHECK(group.rfind(models::describe(observation.kind).group, 0) == 0);
  }
}

TEST_CASE("result.json without a group's observation detail lists the rest unchanged",
          "[io][result_json]") {
  models::AdjustmentResult result = adjusted_small_block();
  REQUIRE(result.summary.converged());
  // One down-weighted and one rejected image observation: both stay listed.
  result.observations[3].weight = 0.5;
  result.observations[7].rejected = true;
  const json full = streamed(result);
  for (const std::vector<std::string>& named :
       {std::vector<std::string>{"image"}, std::vector<std::string>{"gps", "imu"}}) {
    std::stringstream text;
    io::write_result_json(result, text, {named});
    json short_document = json::parse(text);
    const json kept = kept_entries(full, named);
    CHECK(short_document["observations"] == kept);
    CHECK(short_document["observations"].size() < full["observations"].size());
    // Each group left out counts its entries not written; every other key as in the full file.
    std::int64_t left_out = 0;
    for (json& group : short_document["groups"]) {
      const std::string name = group["name"].get<std::string>();
      const std::string kind = name.substr(0, name.find('.'));
      const bool named_group = std::find(named.begin(), named.end(), kind) != named.end();
      CHECK(group.contains("observations_left_out") == named_group);
      if (!named_group) continue;
      left_out += group["observations_left_out"].get<std::int64_t>();
      group.erase("observations_left_out");
    }
    CHECK(left_out == static_cast<std::int64_t>(full["observations"].size() - kept.size()));
    short_document["observations"] = full["observations"];
    CHECK(short_document.dump() == full.dump());
  }
}
