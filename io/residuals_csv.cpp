// residuals.csv (see residuals_csv.hpp).
#include "io/residuals_csv.hpp"

#include "io/result_json.hpp"

#include <fmt/format.h>

#include <array>
#include <string>
#include <vector>

namespace alidade::io {
namespace {

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// Names of the residual components of one observation: image x, y; gps
// X, Y, Z; the observed angles of an imu record and the observed (not
// fixed) coordinates of a control point, as the problem builder keeps them.
std::vector<std::string> component_names(const models::Block& block,
                                         const ObservationResult& observation) {
  static const std::array<std::string, 3> kXyz{"X", "Y", "Z"};
  static const std::array<std::string, 3> kRph{"roll", "pitch", "heading"};
  std::vector<std::string> names;
  switch (observation.kind) {
    case models::ObservationKind::image:
      return {"x", "y"};
    case models::ObservationKind::gps:
      return {kXyz.begin(), kXyz.end()};
    case models::ObservationKind::imu:
      for (int c = 0; c < 3; ++c)
        if (block.imu[observation.index].observed[c]) names.push_back(kRph[c]);
      return names;
    case models::ObservationKind::control: {
      const models::Point& point = block.points[observation.index];
      for (int c = 0; c < 3; ++c)
        if (point.observed[c] && point.sigma_m[c] != 0) names.push_back(kXyz[c]);
      return names;
    }
  }
  return names;
}

}  // namespace

void write_residuals_csv(const AdjustmentResult& result, std::ostream& out) {
  out << "kind,photo,point,component,residual,sigma,redundancy,w,mdb,rejected\n";
  for (const auto& observation : result.observations) {
    const std::vector<std::string> names = component_names(result.block, observation);
    for (size_t c = 0; c < observation.residual.size(); ++c)
      out << fmt::format("{},{},{},{},{:.9g},{:.9g},{:.6g},{:.6g},{:.9g},{}\n",
                         models::observation_kind_name(observation.kind),
                         csv_field(observation.photo), csv_field(observation.point),
                         c < names.size() ? names[c] : std::to_string(c), observation.residual[c],
                         observation.sigma[c], observation.redundancy[c], observation.w[c],
                         observation.mdb[c], observation.rejected ? 1 : 0);
  }
}

}  // namespace alidade::io
