// The `test` sub-command (see test_command.hpp).
#include "alidade/cli/test_command.hpp"
#include "alidade/cli/run_guarded.hpp"

#include "alidade/io/report/parameter_units.hpp"
#include "alidade/io/report/stored_result.hpp"
#include "alidade/lsq/statistics.hpp"
#include "alidade/models/input_error.hpp"

#include <fmt/core.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace alidade::cli {
namespace {

struct Row {
  Eigen::Index index;  // in the auxiliary parameters
  double value;        // w
};

// Why `name` is not among the auxiliary parameters of the result: fixed, a
// photo or point parameter, or unknown.
[[noreturn]] void not_testable(const io::StoredResult& result, const std::string& name) {
  const auto it = std::find(result.names.begin(), result.names.end(), name);
  if (it == result.names.end())
    throw models::InputError({result.file, 0}, "no auxiliary parameter of that name", name);
  if (result.sigmas[it - result.names.begin()] == 0)
    throw models::InputError({result.file, 0},
                             "the parameter is fixed in this adjustment (nothing to test; "
                             "estimate it to test it)",
                             name);
  throw models::InputError({result.file, 0},
                           "not an auxiliary parameter (photo and point parameters are not tested)",
                           name);
}

std::vector<Row> parse_hypotheses(const io::StoredResult& result,
                                  const std::vector<std::string>& hypotheses) {
  std::vector<Row> rows;
  auto add = [&rows, &result](Eigen::Index index, double value) {
    for (const Row& row : rows)
      if (row.index == index)
        throw models::InputError({}, "parameter named twice in the hypotheses",
                                 result.auxiliary_names[index]);
    rows.push_back({index, value});
  };
  for (const std::string& hypothesis : hypotheses) {
    const auto equals = hypothesis.find('=');
    if (equals != std::string::npos) {
      const std::string name = hypothesis.substr(0, equals);
      const auto index = result.auxiliary_index(name);
      if (!index) not_testable(result, name);
      const std::string where = "hypothesis '" + hypothesis + "'";
      add(*index, io::parse_parameter_value(name, hypothesis.substr(equals + 1), {&where, 0}));
    } else {
      const auto indices = result.auxiliary_group(hypothesis);
      if (indices.empty())
        throw models::InputError({result.file, 0}, "no auxiliary parameter or group of that name",
                                 hypothesis);
      for (const Eigen::Index index : indices) add(index, 0.0);
    }
  }
  return rows;
}

int run_test(const std::string& file, const std::vector<std::string>& hypotheses, double alpha) {
  if (!(alpha > 0 && alpha < 1))
    throw models::InputError({}, "--alpha must be in (0, 1)", std::to_string(alpha));
  const io::StoredResult result = io::read_stored_result(file);
  const std::vector<Row> rows = parse_hypotheses(result, hypotheses);
  const auto h = static_cast<Eigen::Index>(rows.size());
  Eigen::VectorXd x(h), w(h);
  Eigen::MatrixXd Q(h, h);
  for (Eigen::Index i = 0; i < h; ++i) {
    const std::string& name = result.auxiliary_names[rows[i].index];
    const auto value = result.value(name);
    if (!value || !std::isfinite(*value))
      throw models::InputError({file, 0}, "no value for the parameter", name);
    x(i) = *value;
    w(i) = rows[i].value;
    for (Eigen::Index j = 0; j < h; ++j) {
      Q(i, j) = result.auxiliary_cofactors(rows[i].index, rows[j].index);
      if (!std::isfinite(Q(i, j)))
        throw models::InputError({file, 0}, "cofactor not available for " + name + " and",
                                 result.auxiliary_names[rows[j].index]);
    }
  }
  if (!(result.redundancy > 0) || !(result.sigma0 > 0))
    throw models::InputError({file, 0}, "the adjustment has no redundancy or sigma0");
  const Eigen::MatrixXd H = Eigen::MatrixXd::Identity(h, h);
  lsq::HypothesisTest test;
  try {
    test = lsq::f_test(H, w, x, Q, result.sigma0, result.redundancy, alpha);
  } catch (const std::invalid_argument& error) {
    throw models::InputError({file, 0}, error.what());
  }
  fmt::print("{}: sigma0 {:.4f}, redundancy {}\n", file, result.sigma0, result.redundancy);
  fmt::print("H0 ({} row{}):\n", h, h == 1 ? "" : "s");
  for (Eigen::Index i = 0; i < h; ++i) {
    const std::string& name = result.auxiliary_names[rows[i].index];
    const io::DisplayUnit shown = io::display_unit(name);
    fmt::print("  {} = {:.6g}{}   (estimate {:.6g}{} +- {:.3g}{})\n", name, w(i) * shown.per_si,
               shown.unit, x(i) * shown.per_si, shown.unit,
               result.sigma0 * std::sqrt(Q(i, i)) * shown.per_si, shown.unit);
  }
  fmt::print("T = {:.4f}, F(1 - {}; {}, {}) = {:.4f}, p = {:.4g}\n", test.statistic, alpha, h,
             result.redundancy, test.critical, test.p_value);
  fmt::print("decision: {} (H0 {} at alpha = {})\n",
             test.rejected ? "significant" : "not significant", test.rejected ? "rejected" : "kept",
             alpha);
  return kSuccess;
}

}  // namespace

void add_test_command(CLI::App& app, Action& action) {
  auto file = std::make_shared<std::string>();
  auto hypotheses = std::make_shared<std::vector<std::string>>();
  auto alpha = std::make_shared<double>(0.001);
  CLI::App* command = app.add_subcommand(
      "test", "F-test of auxiliary parameters of a result.json: NAME=VALUE or a group NAME (= 0)");
  command->add_option("result", *file, "RESULT.json")->required();
  command
      ->add_option("hypotheses", *hypotheses,
                   "NAME=VALUE (SI units or with a unit, e.g. 120arcsec, 153.02mm) or NAME (all "
                   "components = 0)")
      ->required();
  command->add_option("--alpha", *alpha, "significance level (default 0.001)");
  command->callback([&action, file, hypotheses, alpha] {
    action = [file, hypotheses, alpha] {
      return run_guarded("test", [&] { return run_test(*file, *hypotheses, *alpha); });
    };
  });
}

}  // namespace alidade::cli
