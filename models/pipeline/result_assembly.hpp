// Filling the AdjustmentResult (models/pipeline/adjustment_result.hpp) from
// an adjusted block: each function fills one part of the result from the
// lsq problem, its covariance and reliability, and the block. adjust_block
// (models/pipeline/adjust_block.hpp) calls them once the last solve is done.
#pragma once

#include "alidade/lsq/covariance.hpp"
#include "alidade/lsq/statistics.hpp"
#include "alidade/models/block.hpp"
#include "alidade/models/pipeline/adjustment_result.hpp"
#include "alidade/models/problem_builder.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace alidade::models {

// The photo and point ids an observation refers to (empty where it has none).
void describe_source(const Block& block, const ObservationSource& source, std::string& photo,
                     std::string& point);

// Every reported parameter with its given value (`given` holds the values
// before the solve), a posteriori sigma and (auxiliary) t-value of the
// difference, the full auxiliary cofactor matrix, and the correlations
// |rho| >= 0.9 among them.
void fill_parameters(const BlockProblem& built, const lsq::Covariance& covariance,
                     const Eigen::VectorXd& given, double sigma0, AdjustmentResult& result);

// F-test per auxiliary block with free or weighted components: H0 "the
// block keeps its given value" (`given` holds the values before the solve).
void fill_block_tests(const lsq::Problem& problem, const Eigen::VectorXd& given, double sigma0,
                      AdjustmentResult& result);

// Every observation with its residuals, sigmas and reliability.
void fill_observations(const BlockProblem& built, const Block& block, const lsq::Reliability& r,
                       const std::vector<double>& weight, AdjustmentResult& result);

// Group statistics with the RMS per component of the full set of the group's kind.
void fill_groups(const lsq::Problem& problem, const std::vector<lsq::GroupStatistics>& statistics,
                 const AdjustmentResult& adjusted, std::vector<GroupResult>& groups);

// Differences at the check points, intersected from the adjusted orientations.
void fill_checkpoints(const BlockProblem& built, AdjustmentResult& result);

// Title, frame and the numbers of photos, points and observations.
void fill_counts(const Block& block, AdjustmentResult& result);

}  // namespace alidade::models
