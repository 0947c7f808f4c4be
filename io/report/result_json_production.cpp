// The production keys of result.json; see result_json_production.hpp.
#include "alidade/io/report/result_json_production.hpp"

namespace alidade::io {

using json = nlohmann::ordered_json;

namespace {

json vector_json(const Eigen::VectorXd& v) {
  json out = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v[i]);
  return out;
}

json effects_json(const std::vector<models::BlunderEffect>& effects) {
  json out = json::array();
  for (const auto& e : effects) out.push_back({{"name", e.name}, {"bound", e.bound}});
  return out;
}

}  // namespace

json run_json(const models::AdjustmentResult& result) {
  json rounds = json::array(), phases = json::array();
  for (const auto& round : result.rounds)
    rounds.push_back({{"label", round.label},
                      {"first_log_entry", round.first_log_entry},
                      {"log_entries", round.log_entries}});
  for (const auto& phase : result.phases)
    phases.push_back({{"name", phase.name}, {"round", phase.round}, {"seconds", phase.seconds}});
  const auto& run = result.run;
  return {{"program", run.program},         {"version", run.version},
          {"started_utc", run.started_utc}, {"command_line", run.command_line},
          {"rounds", std::move(rounds)},    {"phases", std::move(phases)}};
}

json counts_json(const models::AdjustmentResult& r) {
  return {{"photos", r.photos},
          {"points", r.points},
          {"control_points", r.control_points},
          {"check_points", r.check_points},
          {"image_observations", r.image_observations},
          {"check_point_rays", r.check_point_rays},
          {"gps_observations", r.gps_observations},
          {"imu_observations", r.imu_observations},
          {"observation_components", r.summary.observations},
          {"unknowns", r.summary.unknowns}};
}

json a_priori_sigmas_json(const models::AdjustmentResult& result) {
  json groups = json::array();
  for (const auto& g : result.a_priori_sigmas)
    groups.push_back({{"group", g.group},
                      {"observations", g.observations},
                      {"smallest", g.smallest},
                      {"largest", g.largest},
                      {"variance_factor", g.variance_factor},
                      {"source", g.source}});
  return groups;
}

json precision_json(const models::AdjustmentResult& result) {
  const models::PrecisionSummary& p = result.precision;
  json sigmas = json::array(), external = json::array();
  for (const auto& s : p.sigmas)
    sigmas.push_back({{"quantity", s.quantity},
                      {"component", s.component},
                      {"count", s.count},
                      {"mean", s.mean},
                      {"largest", s.largest},
                      {"worst", s.worst}});
  for (const auto& g : p.external)
    external.push_back({{"group", g.group},
                        {"largest", g.largest},
                        {"photo", g.photo},
                        {"point", g.point},
                        {"component", g.component},
                        {"uncontrolled", g.uncontrolled}});
  return {{"sigmas", std::move(sigmas)},
          {"external", std::move(external)},
          {"largest_external", p.largest_external},
          {"tie_point_effects", effects_json(p.tie_points)},
          {"auxiliary_effects", effects_json(p.auxiliary)}};
}

json point_residuals_json(const models::AdjustmentResult& result) {
  json points = json::array();
  for (const auto& p : result.point_residuals) {
    json rays = json::array();
    for (const auto& ray : p.rays)
      rays.push_back({{"photo", ray.photo},
                      {"residual", vector_json(ray.residual_m)},
                      {"rejected", ray.rejected}});
    points.push_back({{"point", p.point},
                      {"kind", p.kind == models::PointKind::check ? "check" : "control"},
                      {"residual", vector_json(p.residual_m)},
                      {"rays", std::move(rays)}});
  }
  return points;
}

void add_production_keys(const models::AdjustmentResult& result, json& document) {
  document["run"] = run_json(result);
  document["counts"] = counts_json(result);
  document["a_priori_sigmas"] = a_priori_sigmas_json(result);
  document["precision"] = precision_json(result);
  document["point_residuals"] = point_residuals_json(result);
}

}  // namespace alidade::io
