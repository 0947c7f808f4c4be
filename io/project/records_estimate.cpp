// Parser of `estimate NAME... [sigma.NAME=VALUE ...]`.
//
// Names go into Block::estimates as written; the problem builder resolves
// them. `sigma.NAME=` must name one of the record's own NAMEs and makes that
// parameter weighted (a prior with that sigma, > 0) instead of free. Its
// value is read in the unit of the parameter (parameter_components.hpp);
// when NAME stops at a group (`sigma.mount.m1.lever=0.1,0.1,0.2m`), the value
// is a vector (one value for all members, or one per member) and the request
// is stored per member (`mount.m1.lever.x`, ...). A parameter may be named in
// one estimate request only.
#include "alidade/io/project/parameter_components.hpp"
#include "alidade/io/project/record_parsers.hpp"

#include <array>
#include <limits>
#include <optional>

namespace alidade::io {

namespace {

void add_request(std::string name, std::optional<double> sigma, const Record& record,
                 std::string_view token, ParseState& state) {
  const auto [entry, inserted] = state.estimated.try_emplace(name, record.position());
  if (!inserted) {
    record.fail("parameter already estimated at " + *entry->second.file + ":" +
                    std::to_string(entry->second.line),
                token);
  }
  state.block.estimates.push_back({std::move(name), sigma, record.position().location()});
}

void read_estimate(Record& record, const Units& units, ParseState& state) {
  record.expect_fields(1, std::numeric_limits<std::size_t>::max(),
                       "estimate NAME... [sigma.NAME=]");
  constexpr std::string_view kSigma = "sigma.";
  for (const Token* token : record.keyed()) {
    if (!token->key.starts_with(kSigma)) {
      record.fail(
          "unknown key '" + std::string(token->key) + "' for record estimate: expected sigma.NAME=",
          token->text);
    }
    const std::string_view name = token->key.substr(kSigma.size());
    bool listed = false;
    for (std::size_t i = 0; i < record.field_count() && !listed; ++i)
      listed = record.field(i) == name;
    if (!listed) record.fail("sigma for a name this estimate record does not list", token->text);
  }
  record.accept_all_keys();
  for (std::size_t i = 0; i < record.field_count(); ++i) {
    const std::string_view name = record.id(i);
    const Token* sigma = record.key(std::string(kSigma) + std::string(name));
    if (!sigma) {
      add_request(std::string(name), std::nullopt, record, name, state);
      continue;
    }
    const auto components = parameter_components(name);
    if (components.empty()) {
      record.fail("sigma for an unknown parameter name (see docs/project-format.md)", name);
    }
    std::array<Kind, kMaxVectorSize> kinds;
    for (std::size_t c = 0; c < components.size(); ++c) kinds[c] = components[c].kind;
    std::array<std::optional<double>, kMaxVectorSize> values;
    parse_vector(sigma->value, std::span(kinds.data(), components.size()), units, record.position(),
                 false, std::span(values.data(), components.size()));
    for (std::size_t c = 0; c < components.size(); ++c) {
      if (!(*values[c] > 0)) record.fail("expected sigma > 0", sigma->text);
      add_request(std::string(name) + std::string(components[c].suffix), values[c], record, name,
                  state);
    }
  }
  record.finish();
}

}  // namespace

std::span<const RecordReader> estimate_records() {
  static constexpr RecordReader kRecords[] = {
      {"estimate", [](Record& r, Units& u, ParseState& s) { read_estimate(r, u, s); }},
  };
  return kRecords;
}

}  // namespace alidade::io
