// The result.json keys of the run's checks (see result_json_warnings.hpp).
#include "alidade/io/report/result_json_warnings.hpp"

namespace alidade::io {

nlohmann::ordered_json warnings_json(const models::AdjustmentResult& result) {
  nlohmann::ordered_json warnings = nlohmann::ordered_json::array();
  for (const models::Warning& warning : result.warnings)
    warnings.push_back({{"check", warning.check}, {"message", warning.message}});
  return warnings;
}

nlohmann::ordered_json rejection_check_json(const models::AdjustmentResult& result) {
  const models::RejectionCheck& check = result.rejection_check;
  return {{"performed", check.performed},     {"tested", check.tested},
          {"alpha0", check.alpha0},           {"expected", check.expected},
          {"upper_bound", check.upper_bound}, {"rejected", check.rejected}};
}

}  // namespace alidade::io
