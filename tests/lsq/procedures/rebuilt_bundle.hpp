// Variants of a pinhole bundle (tests/lsq/pinhole_bundle.hpp) for the tests
// of the procedures: the same blocks, priors, models and a priori
// covariances, with other data (a planted gross error, noise of another
// size) or other groups. And the distance of two solutions in sigmas.
#pragma once

#include "alidade/lsq/covariance.hpp"
#include "lsq/pinhole_bundle.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace alidade::testing {

// `source` again with observation i's data `data(i)`, in group `group(i)`
// of `groups` (variance factors 1).
inline lsq::Problem rebuild(const lsq::Problem& source, const std::vector<std::string>& groups,
                            const std::function<std::vector<double>(lsq::ObservationId)>& data,
                            const std::function<lsq::GroupId(lsq::ObservationId)>& group) {
  lsq::Problem problem;
  for (lsq::BlockId b = 0; b < source.block_count(); ++b) {
    const auto values = source.values(b);
    problem.add_block(source.block_name(b),
                      std::make_shared<const std::vector<std::string>>(source.component_names(b)),
                      std::vector<double>(values.begin(), values.end()), source.is_eliminated(b));
    for (int c = 0; c < source.block_size(b); ++c)
      if (source.state(b, c) == lsq::ComponentState::weighted)
        problem.set_component_prior(b, c, source.prior_value(b, c), source.prior_sigma(b, c));
      else if (source.state(b, c) == lsq::ComponentState::fixed)
        problem.set_component_state(b, c, lsq::ComponentState::fixed);
  }
  for (const std::string& name : groups) problem.add_group(name);
  for (int m = 0; m < source.model_count(); ++m)
    problem.add_model(std::make_shared<PinholeModel>());
  for (lsq::ObservationId i = 0; i < source.observation_count(); ++i) {
    const auto& record = source.observation(i);
    problem.add_observation(record.model, source.observation_blocks(i), data(i),
                            source.covariance(i), group(i));
    problem.set_active(i, record.active);
  }
  return problem;
}

inline std::vector<double> observed(const lsq::Problem& problem, lsq::ObservationId i) {
  const auto data = problem.observation_data(i);
  return {data.begin(), data.end()};
}

// `clean` with `error` added to component `component` of observation k's data.
inline lsq::Problem with_planted_error(const lsq::Problem& clean, lsq::ObservationId k,
                                       int component, double error) {
  std::vector<std::string> groups;
  for (lsq::GroupId g = 0; g < clean.group_count(); ++g) groups.push_back(clean.group_name(g));
  return rebuild(
      clean, groups,
      [&](lsq::ObservationId i) {
        std::vector<double> data = observed(clean, i);
        if (i == k) data[component] += error;
        return data;
      },
      [&](lsq::ObservationId i) { return clean.observation(i).group; });
}

// max |a_j - b_j| / sigma_j over the free and weighted parameters, sigma_j
// from the cofactors `reference` (of a or b; a priori sigma0 = 1).
inline double largest_difference_in_sigmas(const lsq::Problem& a, const lsq::Problem& b,
                                           const lsq::Covariance& reference) {
  double largest = 0;
  for (lsq::BlockId block = 0; block < a.block_count(); ++block) {
    if (a.is_block_fixed(block)) continue;
    const Eigen::MatrixXd Q = reference.cofactor(block, block);
    for (int c = 0; c < a.block_size(block); ++c) {
      if (a.state(block, c) == lsq::ComponentState::fixed) continue;
      const double difference = std::abs(a.values(block)[c] - b.values(block)[c]);
      largest = std::max(largest, difference / std::sqrt(Q(c, c)));
    }
  }
  return largest;
}

}  // namespace alidade::testing
