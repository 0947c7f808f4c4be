// The datum in the result, and a free network's parameters; see free_network_result.hpp.
#include "alidade/models/pipeline/free_network_result.hpp"

#include "alidade/lsq/inner_constraints.hpp"
#include "alidade/models/free_network.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace alidade::models {
namespace {

std::string listed(const std::vector<std::string>& names) {
  std::string text;
  constexpr std::size_t kShown = 12;
  for (std::size_t k = 0; k < names.size() && k < kShown; ++k) text += (k ? ", " : "") + names[k];
  if (names.size() > kShown) text += ", ... (" + std::to_string(names.size() - kShown) + " more)";
  return text;
}

std::string free_network_detail(const Block& block, const BlockProblem& built) {
  const std::string on = built.free_network.all_points
                             ? "all " + std::to_string(built.free_network.points.size()) + " points"
                             : "the points " + listed(block.free_network.points);
  return "inner constraints (3 translations, 3 rotations, scale) on " + on +
         ", minimum trace of their covariance";
}

std::vector<std::string> weighted_photos_and_points(const BlockProblem& built) {
  std::vector<std::string> names;
  for (const auto* list : {&built.photo, &built.point})
    for (const lsq::BlockId b : *list)
      for (int c = 0; b >= 0 && c < built.problem.block_size(b); ++c)
        if (built.problem.state(b, c) == lsq::ComponentState::weighted)
          names.push_back(built.problem.component_name(b, c));
  return names;
}

}  // namespace

void describe_datum(const Block& block, const BlockProblem& built, AdjustmentResult& result) {
  const std::vector<std::string> weighted = weighted_photos_and_points(built);
  const bool control = std::any_of(block.points.begin(), block.points.end(),
                                   [](const Point& p) { return p.kind == PointKind::control; });
  std::vector<std::string> fixed;
  for (const FixRequest& fix : block.fixes) fixed.push_back(fix.name);
  if (built.free_network.directions > 0) {
    result.datum = "free";
    result.datum_detail = free_network_detail(block, built);
  } else if (!fixed.empty()) {
    result.datum = "fixed";
    result.datum_detail = "held at their given values: " + listed(fixed);
  } else if (!weighted.empty()) {
    result.datum = "weighted";
    result.datum_detail = "weighted photos and points: " + listed(weighted);
  } else if (!block.gps.empty() || !block.imu.empty() || control) {
    result.datum = "observed";
    result.datum_detail = "by the GPS, IMU and control observations";
  } else {
    result.datum = "none";
    result.datum_detail = "no observation, fix or datum record defines it";
  }
}

void express_in_free_network_datum(BlockProblem& built, const Eigen::VectorXd& given_values) {
  if (built.free_network.directions > 0) move_to_inner_constraint_datum(built, given_values);
}

void fill_free_network_parameters(const BlockProblem& built, const lsq::SolverOptions& options,
                                  AdjustmentResult& result) {
  if (built.free_network.directions == 0) return;
  const lsq::InnerConstraintCofactors cofactors(built.problem, options, datum_directions(built),
                                                chosen_components(built));
  std::unordered_map<std::string, ParameterResult*> by_name;
  for (ParameterResult& parameter : result.parameters) by_name.emplace(parameter.name, &parameter);
  const double sigma0 = result.summary.sigma0;
  for (const auto* list : {&built.photo, &built.point})
    for (const lsq::BlockId b : *list) {
      if (b < 0) continue;
      const Eigen::MatrixXd q = cofactors.cofactor(b, b);
      for (int c = 0; c < built.problem.block_size(b); ++c) {
        ParameterResult& parameter = *by_name.at(built.problem.component_name(b, c));
        parameter.state = ParameterState::free;
        parameter.sigma = sigma0 * std::sqrt(std::max(q(c, c), 0.0));
      }
    }
}

void explain_missing_datum(const Block& block, lsq::SolverSummary& summary) {
  if (summary.termination != lsq::Termination::rank_deficient || block.free_network.free) return;
  const bool photos_or_points =
      std::any_of(summary.undetermined_parameters.begin(), summary.undetermined_parameters.end(),
                  [](const std::string& name) {
                    return name.starts_with("photo.") || name.starts_with("point.");
                  });
  if (!photos_or_points) return;
  summary.message +=
      ". A block that neither control points nor GPS/IMU observations place has no datum: "
      "write `datum free` (a free network with inner constraints) or hold one photo and one "
      "coordinate of another, e.g. `fix photo.ID1 photo.ID2.X` (docs/adjustment.md, "
      "\"Free networks\")";
}

}  // namespace alidade::models
