// Parsers of the setting records: title, frame, units, sigma, adjust,
// gps_drift, imu_drift, datum_transfer. All but `units` may appear once per
// project; `units` changes the defaults from its line to the end of its file.
#include "alidade/io/project/record_parsers.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <type_traits>

namespace alidade::io {

namespace {

// Fails when a record that may appear once has been given before.
void claim_once(const Record& record, ParseState& state) {
  for (const auto& [name, position] : state.singular_records) {
    if (name == record.name()) {
      record.fail("second '" + std::string(name) + "' record; the first is at " + *position.file +
                      ":" + std::to_string(position.line),
                  name);
    }
  }
  state.singular_records.emplace_back(record.name(), record.position());
}

// Comma-separated words out of `allowed`, each at most once; bit i of the
// result is allowed[i].
template <std::size_t N>
unsigned parse_flags(const Token& token, const std::array<std::string_view, N>& allowed,
                     const Record& record) {
  unsigned flags = 0;
  std::string_view rest = token.value;
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::string_view word = rest.substr(0, comma);
    std::size_t i = 0;
    while (i < N && allowed[i] != word) ++i;
    if (i == N) {
      std::string message = "expected ";
      message.append(token.key).append("= a list of ");
      for (std::size_t k = 0; k < N; ++k) message.append(k ? "," : "").append(allowed[k]);
      record.fail(message, token.text);
    }
    if (flags & (1u << i)) {
      record.fail(std::string("'").append(word).append("' listed twice"), token.text);
    }
    flags |= 1u << i;
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return flags;
}

bool parse_switch(const Token& token, const Record& record) {
  if (token.value == "on") return true;
  if (token.value == "off") return false;
  record.fail("expected " + std::string(token.key) + "=on or off", token.text);
}

models::DriftScope parse_scope(Record& record) {
  const Token* scope = record.key("scope");
  if (!scope || scope->value == "block") return models::DriftScope::block;
  if (scope->value == "strip") return models::DriftScope::strip;
  record.fail("expected scope=block or scope=strip", scope->text);
}

const Token& required_key(Record& record, std::string_view key) {
  const Token* token = record.key(key);
  if (!token) record.fail("missing key " + std::string(key) + "=", record.name());
  return *token;
}

double positive(double value, const Token& token, const Record& record) {
  if (!(value > 0)) record.fail("expected " + std::string(token.key) + " > 0", token.text);
  return value;
}

// robust=off|huber|danish, or huber:K / danish:C with a plain number
// K, C > 0 (finite) as the function's constant.
void read_robust(const Token& token, const Record& record, models::AdjustSettings& adjust) {
  const std::size_t colon = token.value.find(':');
  const std::string_view name = token.value.substr(0, colon);
  if (name == "off") {
    adjust.robust = models::Robust::off;
  } else if (name == "huber") {
    adjust.robust = models::Robust::huber;
  } else if (name == "danish") {
    adjust.robust = models::Robust::danish;
  } else {
    record.fail("expected robust=off, huber or danish", token.text);
  }
  adjust.robust_constant.reset();
  if (colon == std::string_view::npos) return;
  if (adjust.robust == models::Robust::off) record.fail("robust=off takes no constant", token.text);
  const std::string_view text = token.value.substr(colon + 1);
  double constant = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), constant);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(constant) ||
      !(constant > 0)) {
    record.fail(adjust.robust == models::Robust::huber ? "expected robust=huber:K with K > 0"
                                                       : "expected robust=danish:C with C > 0",
                token.text);
  }
  adjust.robust_constant = constant;
}

void read_title(Record& record, ParseState& state) {
  claim_once(record, state);
  record.expect_fields(1, 1, "one TEXT (quote text with blanks)");
  record.finish();
  state.block.title = std::string(record.field(0));
}

void read_frame(Record& record, const Units& units, ParseState& state) {
  claim_once(record, state);
  const Token* model = record.key("model");
  record.finish();
  const SourcePosition& at = record.position();
  models::Frame frame;
  const std::string_view kind = record.field_count() > 0 ? record.field(0) : std::string_view();
  if (model != nullptr && kind != "utm")
    record.fail("model= applies to frame utm only", model->text);
  if (kind == "geocentric") {
    record.expect_fields(1, 1, "geocentric");
    frame.kind = models::FrameKind::geocentric;
  } else if (kind == "utm") {
    record.expect_fields(2, 2, "utm ZONE (1..60 and N or S, e.g. 31N)");
    const std::string_view zone = record.field(1);
    const char hemisphere = zone.empty() ? '\0' : zone.back();
    const bool known =
        hemisphere == 'N' || hemisphere == 'S' || hemisphere == 'n' || hemisphere == 's';
    if (!known) record.fail("expected a UTM zone 1..60 followed by N or S", zone);
    const std::string_view number = zone.substr(0, zone.size() - 1);
    if (number.empty() || number.front() == '+' || number.front() == '-') {
      record.fail("expected a UTM zone 1..60 followed by N or S", zone);
    }
    frame.kind = models::FrameKind::utm;
    frame.utm_zone = parse_integer(number, at);
    frame.northern = hemisphere == 'N' || hemisphere == 'n';
    if (frame.utm_zone < 1 || frame.utm_zone > 60) record.fail("UTM zone must be 1..60", zone);
    if (model != nullptr) {
      if (model->value == "plane") {
        frame.utm_model = models::UtmModel::plane;
      } else if (model->value != "rigorous") {
        record.fail("expected model=rigorous or model=plane", model->text);
      }
    }
  } else if (kind == "local") {
    record.expect_fields(4, 4, "local LAT LON H");
    frame.kind = models::FrameKind::local;
    frame.origin_lat = parse_quantity(record.field(1), Kind::angle, units, at);
    frame.origin_lon = parse_quantity(record.field(2), Kind::angle, units, at);
    frame.origin_h = parse_quantity(record.field(3), Kind::length, units, at);
    if (std::abs(frame.origin_lat) > std::numbers::pi / 2) {
      record.fail("latitude must lie within -90..90 deg", record.field(1));
    }
    if (std::abs(frame.origin_lon) > std::numbers::pi) {
      record.fail("longitude must lie within -180..180 deg", record.field(2));
    }
  } else {
    record.fail("expected geocentric, utm ZONE or local LAT LON H",
                record.field_count() > 0 ? kind : record.name());
  }
  state.block.frame = frame;
}

void read_units(Record& record, Units& units) {
  record.expect_fields(0, 0, "only keys length= image= angle= time=");
  Units changed = units;
  bool any = false;
  const auto set = [&](std::string_view key, auto lookup, double& factor, const char* expected) {
    const Token* token = record.key(key);
    if (!token) return;
    const auto value = lookup(token->value);
    if (!value) record.fail(std::string("unknown unit: expected ") + expected, token->text);
    factor = *value;
    any = true;
  };
  set("length", length_unit_m, changed.length_m, "length=m, cm, mm or um");
  set("image", length_unit_m, changed.image_m, "image=m, cm, mm or um");
  set("angle", angle_unit_rad, changed.angle_rad, "angle=deg, gon, rad, mrad, arcsec or arcmin");
  set("time", time_unit_s, changed.time_s, "time=s");
  record.finish();
  if (!any) record.fail("expected at least one of length= image= angle= time=", record.name());
  units = changed;
}

// Each key a vector of the group's components (image x,y; gps and control
// X,Y,Z; imu roll,pitch,heading) or one value for all, every one > 0.
void read_sigma(Record& record, const Units& units, ParseState& state) {
  claim_once(record, state);
  record.expect_fields(0, 0, "only keys image= gps= imu= control=");
  models::DefaultSigmas& sigmas = state.block.sigmas;
  sigmas.where = record.position().location();
  const auto set = [&](std::string_view key, Kind kind, auto& sigma) {
    const Token* token = record.key(key);
    if (!token) return;
    std::array<Kind, std::decay_t<decltype(sigma)>::SizeAtCompileTime> kinds;
    kinds.fill(kind);
    std::array<std::optional<double>, kinds.size()> values;
    parse_vector(token->value, kinds, units, record.position(), false, values);
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      sigma[static_cast<Eigen::Index>(i)] = positive(*values[i], *token, record);
    }
  };
  set("image", Kind::image, sigmas.image_m);
  set("gps", Kind::length, sigmas.gps_m);
  set("imu", Kind::angle, sigmas.imu_rad);
  set("control", Kind::length, sigmas.control_m);
  record.finish();
}

void read_adjust(Record& record, ParseState& state) {
  claim_once(record, state);
  record.expect_fields(0, 0, "only keys");
  const SourcePosition& at = record.position();
  models::AdjustSettings& adjust = state.block.adjust;
  if (const Token* token = record.key("iterations")) {
    adjust.iterations = parse_integer(token->value, at);
    if (adjust.iterations < 1) record.fail("expected iterations >= 1", token->text);
  }
  if (const Token* token = record.key("tolerance")) {
    adjust.tolerance = positive(parse_number(token->value, at), *token, record);
  }
  if (const Token* token = record.key("vce")) adjust.vce = parse_switch(*token, record);
  if (const Token* token = record.key("snooping")) adjust.snooping = parse_switch(*token, record);
  for (const auto& [key, probability] :
       {std::pair{"alpha", &adjust.alpha}, std::pair{"beta", &adjust.beta}}) {
    if (const Token* token = record.key(key)) {
      *probability = parse_number(token->value, at);
      if (!(*probability > 0 && *probability < 1)) {
        record.fail("expected " + std::string(key) + " between 0 and 1", token->text);
      }
    }
  }
  if (const Token* token = record.key("robust")) read_robust(*token, record, adjust);
  if (const Token* token = record.key("max_rejected_share")) {
    adjust.max_rejected_share = parse_number(token->value, at);
    if (!(adjust.max_rejected_share > 0 && adjust.max_rejected_share <= 1))
      record.fail("expected max_rejected_share above 0 and at most 1", token->text);
  }
  record.finish();
}

void read_gps_drift(Record& record, ParseState& state) {
  claim_once(record, state);
  record.expect_fields(0, 0, "only keys scope= estimate=");
  models::GpsDrift& drift = state.block.gps_drift;
  drift.scope = parse_scope(record);
  const unsigned flags = parse_flags(required_key(record, "estimate"),
                                     std::array<std::string_view, 2>{"shift", "velocity"}, record);
  record.finish();
  drift.shift = flags & 1u;
  drift.velocity = flags & 2u;
  drift.where = record.position().location();
}

void read_imu_drift(Record& record, ParseState& state) {
  claim_once(record, state);
  record.expect_fields(0, 0, "only keys scope= estimate= angles=");
  models::ImuDrift& drift = state.block.imu_drift;
  drift.scope = parse_scope(record);
  const unsigned flags = parse_flags(required_key(record, "estimate"),
                                     std::array<std::string_view, 2>{"offset", "rate"}, record);
  drift.offset = flags & 1u;
  drift.rate = flags & 2u;
  if (const Token* angles = record.key("angles")) {
    const unsigned listed =
        parse_flags(*angles, std::array<std::string_view, 3>{"roll", "pitch", "heading"}, record);
    for (unsigned i = 0; i < 3; ++i) drift.angles[i] = listed & (1u << i);
  }
  record.finish();
  drift.where = record.position().location();
}

void read_datum_transfer(Record& record, ParseState& state) {
  claim_once(record, state);
  record.expect_fields(0, 0, "only the key estimate=");
  const unsigned flags =
      parse_flags(required_key(record, "estimate"),
                  std::array<std::string_view, 3>{"shift", "scale", "rotation"}, record);
  record.finish();
  models::DatumTransfer& datum = state.block.datum;
  datum.shift = flags & 1u;
  datum.scale = flags & 2u;
  datum.rotation = flags & 4u;
  datum.where = record.position().location();
}

}  // namespace

std::span<const RecordReader> setting_records() {
  static constexpr RecordReader kRecords[] = {
      {"units", [](Record& r, Units& u, ParseState&) { read_units(r, u); }},
      {"title", [](Record& r, Units&, ParseState& s) { read_title(r, s); }},
      {"frame", [](Record& r, Units& u, ParseState& s) { read_frame(r, u, s); }},
      {"sigma", [](Record& r, Units& u, ParseState& s) { read_sigma(r, u, s); }},
      {"adjust", [](Record& r, Units&, ParseState& s) { read_adjust(r, s); }},
      {"gps_drift", [](Record& r, Units&, ParseState& s) { read_gps_drift(r, s); }},
      {"imu_drift", [](Record& r, Units&, ParseState& s) { read_imu_drift(r, s); }},
      {"datum_transfer", [](Record& r, Units&, ParseState& s) { read_datum_transfer(r, s); }},
  };
  return kRecords;
}

}  // namespace alidade::io
