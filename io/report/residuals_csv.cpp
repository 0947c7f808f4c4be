// residuals.csv (see residuals_csv.hpp). Numbers are written with
// std::to_chars in the general form with 9 (residual, sigma, mdb) or 6
// (redundancy, w, weight) significant digits: the text of printf's %.9g and
// %.6g (both round correctly to nearest), without a format string parsed or
// a string built per number.
#include "alidade/io/report/residuals_csv.hpp"

#include "alidade/io/report/csv_line_buffer.hpp"
#include "alidade/models/observations/observation_kind.hpp"

#include <string>
#include <string_view>

namespace alidade::io {

void write_residuals_csv(const models::AdjustmentResult& result, std::ostream& out) {
  CsvLineBuffer line(out);
  line.text("kind,photo,point,component,residual,sigma,redundancy,w,mdb,rejected,weight\n");
  for (const auto& observation : result.observations) {
    const models::ObservationKindInfo& kind = models::describe(observation.kind);
    for (size_t c = 0; c < observation.residual.size(); ++c) {
      line.text(kind.name), line.character(',');
      line.field(observation.photo), line.character(',');
      line.field(observation.point), line.character(',');
      line.text(kind.component_name(result.block, observation.components[c])), line.character(',');
      line.number(observation.residual[c], 9), line.character(',');
      line.number(observation.sigma[c], 9), line.character(',');
      line.number(observation.redundancy[c], 6), line.character(',');
      line.number(observation.w[c], 6), line.character(',');
      line.number(observation.mdb[c], 9), line.character(',');
      line.character(observation.rejected ? '1' : '0'), line.character(',');
      line.number(observation.weight, 6);
      line.end_line();
    }
  }
}

}  // namespace alidade::io
