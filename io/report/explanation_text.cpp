// The text of `alidade explain` (see explanation_text.hpp).
#include "alidade/io/report/explanation_text.hpp"

#include "alidade/io/report/parameter_units.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace alidade::io {
namespace {

std::string observation_name(const models::ObservationKey& key) {
  std::string name = key.kind;
  if (!key.photo.empty()) name += " " + key.photo;
  if (!key.point.empty()) name += " " + key.point;
  return name;
}

void append_statistics(std::string& out, const models::ObservationLinearisation& lin,
                       const StoredObservation& stored) {
  fmt::format_to(
      std::back_inserter(out), "{:<9} {:>19} {:>19} {:>16} {:>12} {:>12} {:>9} {:>9} {:>12}\n",
      "row", "observed l", "computed f(x^)", "residual v", "sigma", "weight p", "r", "w", "MDB");
  for (std::size_t r = 0; r < lin.components.size(); ++r) {
    const auto k = static_cast<Eigen::Index>(r);
    const double weight = stored.weight / (stored.sigma[r] * stored.sigma[r]);
    fmt::format_to(std::back_inserter(out),
                   "{:<9} {:>19.12g} {:>19.12g} {:>16.9g} {:>12.9g} {:>12.9g} {:>9.6g} {:>9.6g} "
                   "{:>12.9g}\n",
                   lin.components[r], lin.observed(k), lin.computed(k), stored.residual[r],
                   stored.sigma[r], weight, stored.redundancy[r], stored.w[r], stored.mdb[r]);
  }
}

void append_design_row(std::string& out, const models::ObservationLinearisation& lin,
                       const StoredExplanationInput& input) {
  out += "\ndesign-matrix row A = d f / d x at x^ (SI units per SI unit of the parameter):\n";
  fmt::format_to(std::back_inserter(out), "{:<30} {:>22}", "parameter", "value x^");
  for (const std::string& component : lin.components)
    fmt::format_to(std::back_inserter(out), " {:>16}", "d " + component + "/dx");
  out += "\n";
  for (const models::DesignColumn& column : lin.columns) {
    const auto it = input.state.values.find(column.parameter);
    const double value = it == input.state.values.end() ? std::nan("") : it->second;
    fmt::format_to(std::back_inserter(out), "{:<30} {:>22.15g}", column.parameter, value);
    for (const double derivative : column.per_row)
      fmt::format_to(std::back_inserter(out), " {:>16.9g}", derivative + 0.0);  // no -0
    out += column.fixed ? "  (fixed)\n" : "\n";
  }
}

void append_effects(std::string& out, const models::ObservationLinearisation& lin,
                    const StoredObservation& stored, const StoredExplanationInput& input,
                    const std::vector<std::vector<models::ParameterEffect>>& effects) {
  if (effects.empty() || effects.front().empty()) {
    out += "\nexternal reliability: no free auxiliary parameters\n";
    return;
  }
  out +=
      "\nexternal reliability: effect on the auxiliary parameters of a bias of one MDB in "
      "the row (SI; in brackets in their sigmas):\n";
  fmt::format_to(std::back_inserter(out), "{:<30}", "parameter");
  for (std::size_t r = 0; r < lin.components.size(); ++r)
    fmt::format_to(std::back_inserter(out), " {:>26}",
                   fmt::format("MDB {:.4g} in {}", stored.mdb[r], lin.components[r]));
  out += "\n";
  for (std::size_t p = 0; p < effects.front().size(); ++p) {
    const std::string& name = effects.front()[p].parameter;
    const double sigma = input.parameters.at(name).sigma;
    fmt::format_to(std::back_inserter(out), "{:<30}", name);
    for (const auto& row : effects)
      fmt::format_to(std::back_inserter(out), " {:>16.6g} ({:>+7.3f})", row[p].effect,
                     row[p].effect / sigma);
    out += "\n";
  }
}

}  // namespace

std::string observation_explanation_text(
    const models::ObservationLinearisation& linearisation, const StoredObservation& stored,
    const StoredExplanationInput& input,
    const std::vector<std::vector<models::ParameterEffect>>& effects) {
  std::string out =
      fmt::format("{} of {} (project {}, sigma0 {:.6g})\n", observation_name(linearisation.key),
                  input.file, input.project, input.sigma0);
  out += "observation equation: l + v = f(x^), residual v = f(x^) - l; SI units (m, rad)";
  out += stored.rejected ? "; REJECTED: its statistics are those of a prediction\n" : "\n";
  fmt::format_to(std::back_inserter(out), "robust weight factor {:.6g}\n\n", stored.weight);
  append_statistics(out, linearisation, stored);
  append_design_row(out, linearisation, input);
  append_effects(out, linearisation, stored, input, effects);
  return out;
}

std::string parameter_explanation_text(const std::string& name, const StoredParameter& parameter,
                                       const models::NormalDiagonal& diagonal,
                                       const std::vector<Correlation>& correlations) {
  std::string out =
      fmt::format("parameter {} ({}, {}); SI units\n", name,
                  parameter.auxiliary ? "auxiliary" : "photo or point", parameter.state);
  const DisplayUnit shown = display_unit(name);
  const auto line = [&out, &shown](const char* label, double si) {
    fmt::format_to(std::back_inserter(out), "{} {:.9g}   ({:.6g}{})\n", label, si,
                   si * shown.per_si, shown.unit);
  };
  line("given", parameter.given);
  line("estimate", parameter.value);
  line("difference", parameter.value - parameter.given);
  line("sigma", parameter.sigma);
  fmt::format_to(
      std::back_inserter(out),
      "\nnormal-equation diagonal N_jj = {:.6g}; largest contributions a^T P a / N_jj:\n",
      diagonal.total);
  for (const models::NormalContribution& contribution : diagonal.largest)
    fmt::format_to(std::back_inserter(out), "  {:>7.3f} %  {}\n", 100 * contribution.share,
                   observation_name(contribution.observation));
  if (!parameter.auxiliary) {
    out += "\ncorrelations: result.json keeps the cofactors of auxiliary parameters only\n";
    return out;
  }
  out += "\nstrongest correlations (auxiliary cofactors of result.json):\n";
  for (const Correlation& correlation : correlations)
    fmt::format_to(std::back_inserter(out), "  {:>+8.4f}  {}\n", correlation.rho,
                   correlation.parameter);
  return out;
}

std::vector<Correlation> strongest_correlations(const StoredResult& cofactors,
                                                const std::string& name, std::size_t count) {
  std::vector<Correlation> correlations;
  const auto j = cofactors.auxiliary_index(name);
  if (!j) return correlations;
  const Eigen::MatrixXd& Q = cofactors.auxiliary_cofactors;
  for (Eigen::Index i = 0; i < Q.rows(); ++i) {
    const double rho = Q(i, *j) / std::sqrt(Q(i, i) * Q(*j, *j));
    if (i != *j && std::isfinite(rho))
      correlations.push_back({cofactors.auxiliary_names[static_cast<std::size_t>(i)], rho});
  }
  std::sort(
      correlations.begin(), correlations.end(),
      [](const Correlation& a, const Correlation& b) { return std::abs(a.rho) > std::abs(b.rho); });
  correlations.resize(std::min(correlations.size(), count));
  return correlations;
}

}  // namespace alidade::io
