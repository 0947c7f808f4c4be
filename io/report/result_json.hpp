// result.json (docs/results.md) from an AdjustmentResult, every value in
// SI units. Required keys: format ("alidade-result/1"), converged,
// iterations, sigma0, redundancy, global_test, groups, parameters,
// correlations, observations (kind, photo, point, residual, redundancy, w,
// mdb, rejected), checkpoints. Extra keys: project, title, termination and
// message (why the adjustment stopped), groups' estimated_factor and rms
// (per component of the group's kind, null for one no observation has),
// parameters' t_value and auxiliary, observations' components (the names of
// their residual rows: x, y; the observed of X, Y, Z or roll, pitch,
// heading), sigma, tau and block_test, checkpoints' rays and failure, rejections, tests (F-tests of
// auxiliary blocks: hypothesis, parameters, statistic, critical, p_value,
// rejected), and
// auxiliary_cofactors {names, matrix} (null where a cofactor is not
// available), warnings and rejection_check (result_json_warnings.hpp), then the
// keys of the production sections (io/report/result_json_production.hpp: run,
// counts, a_priori_sigmas, precision, point_residuals). Non-finite numbers are
// written as null.
#pragma once

#include "alidade/models/pipeline/adjustment_result.hpp"

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <vector>

namespace alidade::io {

// What result.json leaves out (docs/results.md, "Observation detail left
// out"): the `observations` entries of the groups named in `no_detail`, by
// group name (`image.CAMERA`, `gps`, `imu`, `control`) or by kind (`image`:
// every image group). An observation that is rejected or down-weighted
// (weight != 1) keeps its entry, so that the stored state of the adjustment
// (`alidade explain`) stays complete; each group left out has
// `observations_left_out`, the number of entries not written.
struct ResultJsonOptions {
  std::vector<std::string> no_detail;
};

// The document as a tree: write_result_json's text parsed back (for
// callers that read it, such as tests; its size is the document's).
nlohmann::ordered_json result_json(const models::AdjustmentResult& result,
                                   const ResultJsonOptions& options = {});

// Writes the document as a stream, section by section, without building
// it in memory (io/report/json_writer.hpp: indented by two spaces, the
// entries of parameters, observations and robust.downweighted and every
// array of numbers on one line).
void write_result_json(const models::AdjustmentResult& result, std::ostream& out,
                       const ResultJsonOptions& options = {});

}  // namespace alidade::io
