// The keys of result.json (docs/results.md) behind the production sections of
// report.txt: run (program, version, started_utc, command_line, rounds,
// phases), counts, a_priori_sigmas, precision and point_residuals; SI units,
// non-finite numbers as null. Each key from its own function of the result,
// added to the document by add_production_keys.
#pragma once

#include "alidade/models/pipeline/adjustment_result.hpp"

#include <nlohmann/json.hpp>

namespace alidade::io {

nlohmann::ordered_json run_json(const models::AdjustmentResult& result);
nlohmann::ordered_json counts_json(const models::AdjustmentResult& result);
nlohmann::ordered_json a_priori_sigmas_json(const models::AdjustmentResult& result);
nlohmann::ordered_json precision_json(const models::AdjustmentResult& result);
nlohmann::ordered_json point_residuals_json(const models::AdjustmentResult& result);

// Sets the five keys above in `document`.
void add_production_keys(const models::AdjustmentResult& result, nlohmann::ordered_json& document);

}  // namespace alidade::io
