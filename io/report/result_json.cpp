// result.json (see result_json.hpp), written as a stream of sections: one
// function per top-level key, in the document's order, each writing its
// value through the JsonWriter. No document tree is built; the entries of
// the long lists (parameters, observations, down-weighted observations)
// are one line each.
#include "alidade/io/report/result_json.hpp"
#include "alidade/io/report/result_json_production.hpp"
#include "alidade/io/report/result_json_warnings.hpp"

#include "alidade/io/report/json_writer.hpp"
#include "alidade/models/observations/observation_kind.hpp"

#include <sstream>

namespace alidade::io {
namespace {

using json = nlohmann::ordered_json;
using Layout = JsonWriter::Layout;

void write_global_test(JsonWriter& w, const models::AdjustmentResult& result) {
  const auto& test = result.global_test;
  w.begin_object();
  w.member("statistic", test.statistic);
  w.member("lower", test.lower);
  w.member("upper", test.upper);
  w.member("passed", test.passed);
  w.end_object();
}

// Per group (index into result.groups) whether its detail is left out.
std::vector<bool> groups_left_out(const models::AdjustmentResult& result,
                                  const ResultJsonOptions& options) {
  std::vector<bool> left_out(result.groups.size(), false);
  for (std::size_t g = 0; g < result.groups.size(); ++g) {
    const std::string& name = result.groups[g].name;
    const std::string kind = name.substr(0, name.find('.'));
    for (const std::string& named : options.no_detail)
      if (named == name || named == kind) left_out[g] = true;
  }
  return left_out;
}

// Whether the observation's entry is written.
bool listed(const models::ObservationResult& observation, const std::vector<bool>& left_out) {
  const bool in_left_out_group = observation.group >= 0 &&
                                 static_cast<std::size_t>(observation.group) < left_out.size() &&
                                 left_out[static_cast<std::size_t>(observation.group)];
  return !in_left_out_group || observation.rejected || observation.weight != 1;
}

// Per group the number of observation entries left out.
std::vector<std::int64_t> entries_left_out(const models::AdjustmentResult& result,
                                           const std::vector<bool>& left_out) {
  std::vector<std::int64_t> count(result.groups.size(), 0);
  for (const auto& observation : result.observations)
    if (!listed(observation, left_out)) ++count[static_cast<std::size_t>(observation.group)];
  return count;
}

void write_groups(JsonWriter& w, const models::AdjustmentResult& result,
                  const std::vector<bool>& left_out) {
  const std::vector<std::int64_t> not_written = entries_left_out(result, left_out);
  w.begin_array();
  for (std::size_t g = 0; g < result.groups.size(); ++g) {
    const auto& group = result.groups[g];
    w.begin_object();
    w.member("name", group.name);
    w.member("count", group.count);
    w.member("redundancy", group.redundancy);
    w.member("variance_factor", group.variance_factor);
    w.member("estimated_factor", group.estimated_factor);
    w.member("factor_kept", group.factor_kept);
    w.member("rms", group.rms);
    if (left_out[g]) w.member("observations_left_out", not_written[g]);
    w.end_object();
  }
  w.end_array();
}

void write_parameters(JsonWriter& w, const models::AdjustmentResult& result) {
  w.begin_array();
  for (const auto& parameter : result.parameters) {
    w.begin_object(Layout::one_line);
    w.member("name", parameter.name);
    w.member("given", parameter.given);
    w.member("value", parameter.value);
    w.member("difference", parameter.difference);
    w.member("sigma", parameter.sigma);
    w.member("prior_sigma", parameter.prior_sigma);
    w.member("state", models::parameter_state_name(parameter.state));
    w.member("auxiliary", parameter.auxiliary);
    w.member("t_value", parameter.t_value);
    w.end_object();
  }
  w.end_array();
}

void write_correlations(JsonWriter& w, const models::AdjustmentResult& result) {
  w.begin_array();
  for (const auto& correlation : result.correlations) {
    w.begin_object();
    w.member("a", correlation.a);
    w.member("b", correlation.b);
    w.member("rho", correlation.rho);
    w.end_object();
  }
  w.end_array();
}

// What an observation entry names: its kind, photo, point and the names of
// its residual rows ("x", "y"; "X", "Y", "Z"; "roll", ...: observed only).
template <class Observation>
void write_observation_identity(JsonWriter& w, const models::Block& block,
                                const Observation& observation) {
  const models::ObservationKindInfo& info = models::describe(observation.kind);
  w.member("kind", models::observation_kind_name(observation.kind));
  w.member("photo", observation.photo);
  w.member("point", observation.point);
  w.key("components");
  w.begin_array(Layout::one_line);
  for (const int c : observation.components) w.value(info.component_name(block, c));
  w.end_array();
}

void write_observations(JsonWriter& w, const models::AdjustmentResult& result,
                        const std::vector<bool>& left_out) {
  w.begin_array();
  for (const auto& observation : result.observations) {
    if (!listed(observation, left_out)) continue;
    w.begin_object(Layout::one_line);
    write_observation_identity(w, result.block, observation);
    w.member("residual", observation.residual);
    w.member("sigma", observation.sigma);
    w.member("redundancy", observation.redundancy);
    w.member("w", observation.w);
    w.member("tau", observation.tau);
    w.member("mdb", observation.mdb);
    w.member("block_test", observation.block_test);
    w.member("rejected", observation.rejected);
    w.member("weight", observation.weight);
    w.end_object();
  }
  w.end_array();
}

void write_checkpoints(JsonWriter& w, const models::AdjustmentResult& result) {
  w.begin_array();
  for (const auto& checkpoint : result.checkpoints) {
    w.begin_object();
    w.member("point", checkpoint.point);
    const auto& d = checkpoint.difference;
    w.member("difference", std::vector<double>{d.x(), d.y(), d.z()});
    w.member("rays", checkpoint.rays);
    if (!checkpoint.failure.empty()) w.member("failure", checkpoint.failure);
    if (checkpoint.predicted_sigma.allFinite()) {
      const auto& s = checkpoint.predicted_sigma;
      w.member("predicted_sigma", std::vector<double>{s.x(), s.y(), s.z()});
    }
    w.end_object();
  }
  w.end_array();
}

void write_rejections(JsonWriter& w, const models::AdjustmentResult& result) {
  w.begin_array();
  for (const auto& rejection : result.rejections) {
    w.begin_object();
    w.member("round", rejection.round);
    w.member("kind", models::observation_kind_name(rejection.kind));
    w.member("photo", rejection.photo);
    w.member("point", rejection.point);
    w.member("w", rejection.w);
    w.member("critical", rejection.critical);
    w.end_object();
  }
  w.end_array();
}

void write_robust(JsonWriter& w, const models::AdjustmentResult& result) {
  const models::RobustResult& robust = result.robust;
  w.begin_object();
  w.member("function", models::robust_name(robust.function));
  w.member("constant", robust.constant);
  w.member("rounds", robust.rounds);
  w.member("settled", robust.settled);
  w.member("largest_change", robust.largest_change);
  w.member("weights_in_final", robust.weights_in_final);
  w.key("downweighted");
  w.begin_array();
  for (const auto& observation : robust.downweighted) {
    w.begin_object(Layout::one_line);
    write_observation_identity(w, result.block, observation);
    w.member("residual", observation.residual);
    w.member("test", observation.test);
    w.member("weight", observation.weight);
    w.member("rejected", observation.rejected);
    w.end_object();
  }
  w.end_array();
  w.end_object();
}

// vce=on only; null otherwise.
void write_variance_components(JsonWriter& w, const models::AdjustmentResult& result) {
  const models::VarianceComponentResult& vce = result.variance_components;
  if (!vce.estimated) return w.null();
  w.begin_object();
  w.member("rounds", vce.rounds);
  w.member("settled", vce.settled);
  w.member("largest_change", vce.largest_change);
  w.member("minimum_redundancy", vce.minimum_redundancy);
  w.member("kept", vce.kept);
  w.end_object();
}

void write_tests(JsonWriter& w, const models::AdjustmentResult& result) {
  w.begin_array();
  for (const auto& test : result.tests) {
    w.begin_object();
    w.member("hypothesis", test.hypothesis);
    w.member("parameters", test.parameters);
    w.member("statistic", test.test.statistic);
    w.member("critical", test.test.critical);
    w.member("p_value", test.test.p_value);
    w.member("rejected", test.test.rejected);
    w.end_object();
  }
  w.end_array();
}

void write_cofactors(JsonWriter& w, const models::AdjustmentResult& result) {
  const Eigen::MatrixXd& q = result.auxiliary_cofactors;
  w.begin_object();
  w.member("names", result.auxiliary_names);
  w.key("matrix");
  w.begin_array();
  std::vector<double> row(q.cols());
  for (Eigen::Index i = 0; i < q.rows(); ++i) {
    for (Eigen::Index j = 0; j < q.cols(); ++j) row[j] = q(i, j);
    w.value(row);
  }
  w.end_array();
  w.end_object();
}

// The calibration carried over (the `calibration` record), or null.
void write_calibration(JsonWriter& w, const models::Block& block) {
  if (!block.calibration) return w.null();
  w.begin_object();
  w.member("file", block.calibration->file);
  w.member("parameters", block.calibration->names);
  w.member("weighted", block.calibration->weighted);
  w.end_object();
}

void write_datum(JsonWriter& w, const models::AdjustmentResult& result) {
  w.begin_object();
  w.member("kind", result.datum);
  w.member("detail", result.datum_detail);
  w.end_object();
}

void write_adjustment(JsonWriter& w, const models::AdjustmentResult& result) {
  w.member("format", "alidade-result/1");
  w.member("method", result.method);
  w.member("project", result.project);
  w.key("calibration"), write_calibration(w, result.block);
  w.member("title", result.title);
  w.member("converged", result.summary.converged());
  w.member("termination", lsq::termination_name(result.summary.termination));
  w.member("message", result.summary.message);
  w.member("warnings", warnings_json(result));
  w.member("iterations", result.summary.iterations);
  w.member("sigma0", result.summary.sigma0);
  w.member("redundancy", result.summary.redundancy);
  w.key("datum"), write_datum(w, result);
}

// The keys of the production sections (io/report/result_json_production.hpp).
void write_production(JsonWriter& w, const models::AdjustmentResult& result) {
  json production = json::object();
  add_production_keys(result, production);
  for (const auto& [name, value] : production.items()) w.member(name, value);
}

}  // namespace

void write_result_json(const models::AdjustmentResult& result, std::ostream& out,
                       const ResultJsonOptions& options) {
  const std::vector<bool> left_out = groups_left_out(result, options);
  JsonWriter w(out);
  w.begin_object();
  write_adjustment(w, result);
  w.key("global_test"), write_global_test(w, result);
  w.key("groups"), write_groups(w, result, left_out);
  w.key("parameters"), write_parameters(w, result);
  w.key("correlations"), write_correlations(w, result);
  w.key("observations"), write_observations(w, result, left_out);
  w.key("checkpoints"), write_checkpoints(w, result);
  w.key("rejections"), write_rejections(w, result);
  w.member("rejection_check", rejection_check_json(result));
  w.key("robust"), write_robust(w, result);
  w.key("variance_components"), write_variance_components(w, result);
  w.key("tests"), write_tests(w, result);
  w.key("auxiliary_cofactors"), write_cofactors(w, result);
  write_production(w, result);
  w.end_object();
}

json result_json(const models::AdjustmentResult& result, const ResultJsonOptions& options) {
  std::stringstream text;
  write_result_json(result, text, options);
  return json::parse(text);
}

}  // namespace alidade::io
