// residuals.csv (see residuals_csv.hpp).
#include "io/report/residuals_csv.hpp"

#include "io/report/result_json.hpp"
#include "models/observations/observation_kind.hpp"

#include <fmt/format.h>

#include <iterator>
#include <string>

namespace alidade::io {
namespace {

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

void write_residuals_csv(const models::AdjustmentResult& result, std::ostream& out) {
  out << "kind,photo,point,component,residual,sigma,redundancy,w,mdb,rejected,weight\n";
  // Each line is formatted into one reused buffer and written as it is done.
  fmt::memory_buffer line;
  for (const auto& observation : result.observations) {
    const models::ObservationKindInfo& kind = models::describe(observation.kind);
    for (size_t c = 0; c < observation.residual.size(); ++c) {
      line.clear();
      fmt::format_to(
          std::back_inserter(line), "{},{},{},{},{:.9g},{:.9g},{:.6g},{:.6g},{:.9g},{},{:.6g}\n",
          kind.name, csv_field(observation.photo), csv_field(observation.point),
          kind.component_name(result.block, observation.components[c]), observation.residual[c],
          observation.sigma[c], observation.redundancy[c], observation.w[c], observation.mdb[c],
          observation.rejected ? 1 : 0, observation.weight);
      out.write(line.data(), static_cast<std::streamsize>(line.size()));
    }
  }
}

}  // namespace alidade::io
