// result.json (see result_json.hpp).
#include "io/report/result_json.hpp"
#include "io/report/result_json_production.hpp"
#include "io/report/result_json_warnings.hpp"

#include "models/observations/observation_kind.hpp"

namespace alidade::io {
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
                          {"state", parameter.state},
                          {"auxiliary", parameter.auxiliary},
                          {"t_value", parameter.t_value}});
  return parameters;
}

// Names of the residual rows: "x", "y"; "X", "Y", "Z"; "roll", ... (observed only).
json component_names(models::ObservationKind kind, const std::vector<int>& components) {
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
    entry.update({{"residual", observation.residual},
                  {"sigma", observation.sigma},
                  {"redundancy", observation.redundancy},
                  {"w", observation.w},
                  {"tau", observation.tau},
                  {"mdb", observation.mdb},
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

// The calibration carried over (the `calibration` record), or null.
json calibration_json(const models::Block& block) {
  if (!block.calibration) return nullptr;
  return {{"file", block.calibration->file},
          {"parameters", block.calibration->names},
          {"weighted", block.calibration->weighted}};
}

// The keys of the adjustment itself; result_json adds the production keys.
json adjustment_json(const models::AdjustmentResult& result) {
  json correlations = json::array();
  for (const auto& correlation : result.correlations)
    correlations.push_back({{"a", correlation.a}, {"b", correlation.b}, {"rho", correlation.rho}});
  const auto& test = result.global_test;
  return {{"format", "alidade-result/1"},
          {"method", result.method},
          {"project", result.project},
          {"calibration", calibration_json(result.block)},
          {"title", result.title},
          {"converged", result.summary.converged()},
          {"termination", lsq::termination_name(result.summary.termination)},
          {"message", result.summary.message},
          {"warnings", warnings_json(result)},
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
          {"rejection_check", rejection_check_json(result)},
          {"robust", robust_json(result)},
          {"variance_components", variance_components_json(result)},
          {"tests", tests_json(result)},
          {"auxiliary_cofactors", cofactors_json(result)}};
}

}  // namespace

json result_json(const models::AdjustmentResult& result) {
  json document = adjustment_json(result);
  add_production_keys(result, document);
  return document;
}

void write_result_json(const models::AdjustmentResult& result, std::ostream& out) {
  out << result_json(result).dump(2) << '\n';
}

}  // namespace alidade::io
