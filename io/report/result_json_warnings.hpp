// The result.json keys of the run's checks (docs/results.md):
//   "warnings": [{"check": NAME, "message": TEXT}, ...] in the order found
//               (docs/troubleshooting.md lists every check);
//   "rejection_check": {"performed", "tested", "alpha0", "expected",
//               "upper_bound", "rejected"}: the rejections against the number
//               alpha alone produces (models/pipeline/rejection_check.hpp).
#pragma once

#include "alidade/models/pipeline/adjustment_result.hpp"

#include <nlohmann/json.hpp>

namespace alidade::io {

nlohmann::ordered_json warnings_json(const models::AdjustmentResult& result);
nlohmann::ordered_json rejection_check_json(const models::AdjustmentResult& result);

}  // namespace alidade::io
