// residuals.csv (see residuals_csv.hpp). Numbers are written with
// std::to_chars in the general form with 9 (residual, sigma, mdb) or 6
// (redundancy, w, weight) significant digits: the text of printf's %.9g and
// %.6g (both round correctly to nearest), without a format string parsed or
// a string built per number.
#include "io/report/residuals_csv.hpp"

#include "models/observations/observation_kind.hpp"

#include <charconv>
#include <string>
#include <string_view>

namespace alidade::io {
namespace {

// The line buffer: text and numbers appended, written out once full.
class LineBuffer {
 public:
  explicit LineBuffer(std::ostream& out) : out_(out) { text_.reserve(kFlushBytes + 256); }
  ~LineBuffer() { flush(); }
  LineBuffer(const LineBuffer&) = delete;
  LineBuffer& operator=(const LineBuffer&) = delete;

  void text(std::string_view part) { text_.append(part); }
  void character(char c) { text_.push_back(c); }
  // `significant` digits, %g's choice between fixed and exponent form.
  void number(double value, int significant) {
    char digits[32];
    const auto end = std::to_chars(digits, digits + sizeof digits, value,
                                   std::chars_format::general, significant);
    text_.append(digits, end.ptr);
  }
  // A CSV field: quoted (quotes doubled) when it holds a comma, quote or line break.
  void field(std::string_view part) {
    if (part.find_first_of(",\"\n") == std::string_view::npos) return text(part);
    character('"');
    for (const char c : part) c == '"' ? text("\"\"") : character(c);
    character('"');
  }
  void end_line() {
    character('\n');
    if (text_.size() >= kFlushBytes) flush();
  }

 private:
  static constexpr std::size_t kFlushBytes = 1 << 16;
  void flush() {
    out_.write(text_.data(), static_cast<std::streamsize>(text_.size()));
    text_.clear();
  }
  std::ostream& out_;
  std::string text_;
};

}  // namespace

void write_residuals_csv(const models::AdjustmentResult& result, std::ostream& out) {
  LineBuffer line(out);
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
