// The `compare` sub-command (see compare_command.hpp).
#include "alidade/cli/compare_command.hpp"
#include "alidade/cli/run_guarded.hpp"

#include "alidade/io/report/parameter_units.hpp"
#include "alidade/io/report/stored_result.hpp"
#include "alidade/lsq/statistics.hpp"
#include "alidade/models/input_error.hpp"

#include <fmt/core.h>

#include <Eigen/Core>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace alidade::cli {
namespace {

// x and Q of the group's components in `result`, in the order of `names`.
void extract(const io::StoredResult& result, const std::vector<std::string>& names,
             Eigen::VectorXd& x, Eigen::MatrixXd& Q) {
  const auto h = static_cast<Eigen::Index>(names.size());
  std::vector<Eigen::Index> indices;
  for (const std::string& name : names) {
    const auto index = result.auxiliary_index(name);
    if (!index)
      throw models::InputError({result.file, 0}, "no auxiliary parameter of that name", name);
    indices.push_back(*index);
  }
  x.resize(h);
  Q.resize(h, h);
  for (Eigen::Index i = 0; i < h; ++i) {
    const auto value = result.value(names[i]);
    if (!value || !std::isfinite(*value))
      throw models::InputError({result.file, 0}, "no value for the parameter", names[i]);
    x(i) = *value;
    for (Eigen::Index j = 0; j < h; ++j) {
      Q(i, j) = result.auxiliary_cofactors(indices[i], indices[j]);
      if (!std::isfinite(Q(i, j)))
        throw models::InputError({result.file, 0},
                                 "cofactor not available for " + names[i] + " and", names[j]);
    }
  }
}

int run_compare(const std::string& file_a, const std::string& file_b, const std::string& group,
                double alpha) {
  if (!(alpha > 0 && alpha < 1))
    throw models::InputError({}, "--alpha must be in (0, 1)", std::to_string(alpha));
  const io::StoredResult a = io::read_stored_result(file_a);
  const io::StoredResult b = io::read_stored_result(file_b);
  std::vector<std::string> names;
  for (const Eigen::Index i : a.auxiliary_group(group)) names.push_back(a.auxiliary_names[i]);
  if (names.empty())
    throw models::InputError({file_a, 0}, "no auxiliary parameter or group of that name", group);
  const auto in_b = b.auxiliary_group(group);
  if (in_b.size() != names.size())
    throw models::InputError({file_b, 0},
                             "the group has " + std::to_string(in_b.size()) + " components, not " +
                                 std::to_string(names.size()) + " as in " + file_a,
                             group);
  for (const double r : {a.redundancy, b.redundancy})
    if (!(r > 0)) throw models::InputError({}, "an adjustment has no redundancy");
  Eigen::VectorXd xa, xb;
  Eigen::MatrixXd qa, qb;
  extract(a, names, xa, qa);
  extract(b, names, xb, qb);
  const auto h = static_cast<Eigen::Index>(names.size());
  const Eigen::VectorXd d = xa - xb;
  const Eigen::MatrixXd sigma_d = a.sigma0 * a.sigma0 * qa + b.sigma0 * b.sigma0 * qb;
  const double redundancy = a.redundancy + b.redundancy;
  lsq::HypothesisTest test;
  try {
    test = lsq::f_test(Eigen::MatrixXd::Identity(h, h), Eigen::VectorXd::Zero(h), d, sigma_d, 1.0,
                       redundancy, alpha);
  } catch (const std::invalid_argument& error) {
    throw models::InputError({}, error.what(), group);
  }
  fmt::print("A: {} (sigma0 {:.4f}, redundancy {})\n", file_a, a.sigma0, a.redundancy);
  fmt::print("B: {} (sigma0 {:.4f}, redundancy {})\n", file_b, b.sigma0, b.redundancy);
  fmt::print("{:<32} {:>14} {:>14} {:>12} {:>10}\n", "parameter", "A", "B", "A - B", "sigma");
  for (Eigen::Index i = 0; i < h; ++i) {
    const io::DisplayUnit shown = io::display_unit(names[i]);
    fmt::print("{:<32} {:>14.6g} {:>14.6g} {:>12.4g} {:>10.3g}{}\n", names[i], xa(i) * shown.per_si,
               xb(i) * shown.per_si, d(i) * shown.per_si, std::sqrt(sigma_d(i, i)) * shown.per_si,
               shown.unit);
  }
  fmt::print("T = {:.4f}, F(1 - {}; {}, {}) = {:.4f}, p = {:.4g}\n", test.statistic, alpha, h,
             redundancy, test.critical, test.p_value);
  fmt::print("decision: {} ({} {} between A and B at alpha = {})\n",
             test.rejected ? "significant" : "not significant", group,
             test.rejected ? "differs" : "does not differ", alpha);
  return kSuccess;
}

}  // namespace

void add_compare_command(CLI::App& app, Action& action) {
  auto file_a = std::make_shared<std::string>();
  auto file_b = std::make_shared<std::string>();
  auto group = std::make_shared<std::string>();
  auto alpha = std::make_shared<double>(0.001);
  CLI::App* command = app.add_subcommand(
      "compare", "test whether a parameter group differs between two independent adjustments");
  command->add_option("a", *file_a, "A.json")->required();
  command->add_option("b", *file_b, "B.json")->required();
  command->add_option("group", *group, "GROUP (e.g. mount.m1.boresight)")->required();
  command->add_option("--alpha", *alpha, "significance level (default 0.001)");
  command->callback([&action, file_a, file_b, group, alpha] {
    action = [file_a, file_b, group, alpha] {
      return run_guarded("compare", [&] { return run_compare(*file_a, *file_b, *group, *alpha); });
    };
  });
}

}  // namespace alidade::cli
