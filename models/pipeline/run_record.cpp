// The run record's clock; see run_record.hpp.
#include "alidade/models/pipeline/run_record.hpp"

#include <ctime>

namespace alidade::models {

std::string utc_now_iso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace alidade::models
