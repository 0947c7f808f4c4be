// The datum of an adjusted block in the result (AdjustmentResult::datum,
// ::datum_detail; docs/results.md), and the parameters of a free network in
// the datum of its inner constraints (docs/adjustment.md, "Free networks").
//
//   datum_kind: "free" (`datum free`), "fixed" (`fix` records), "weighted"
//       (photos or points weighted by `estimate ... sigma.NAME=`, no `fix`),
//       "observed" (GPS, IMU or control observations only), "none";
//   express_in_free_network_datum: after the last solve, before the result
//       is filled: the estimates of the minimal datum moved into the datum of
//       the inner constraints (models/free_network.hpp);
//   fill_free_network_parameters: after the result is filled: the sigmas of
//       every photo and point component from the S-transformed cofactors
//       (lsq/inner_constraints.hpp), the components of the minimal datum
//       reported free like the others;
//   explain_missing_datum: a rank-deficient solve of a block without
//       `datum free` whose undetermined parameters include photos or points
//       says how to give the block a datum.
#pragma once

#include "alidade/lsq/solver.hpp"
#include "alidade/models/block.hpp"
#include "alidade/models/pipeline/adjustment_result.hpp"
#include "alidade/models/problem_builder.hpp"

#include <Eigen/Core>

namespace alidade::models {

void describe_datum(const Block& block, const BlockProblem& built, AdjustmentResult& result);
void express_in_free_network_datum(BlockProblem& built, const Eigen::VectorXd& given_values);
void fill_free_network_parameters(const BlockProblem& built, const lsq::SolverOptions& options,
                                  AdjustmentResult& result);
void explain_missing_datum(const Block& block, lsq::SolverSummary& summary);

}  // namespace alidade::models
