#include "alidade/io/project/quantity.hpp"

#include <charconv>
#include <cmath>
#include <string>

namespace alidade::io {

namespace {

constexpr double kPi = std::numbers::pi;

bool is_digit(char ch) {
  return ch >= '0' && ch <= '9';
}

// The number at the start of `text`; `rest` receives what follows it.
double leading_number(std::string_view text, std::string_view shown, const SourcePosition& position,
                      std::string_view& rest) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') {
    ++first;
    if (first == last || !(is_digit(*first) || *first == '.')) {
      fail(position, "expected a number", shown);
    }
  }
  double value = 0;
  const auto [end, error] = std::from_chars(first, last, value);
  if (error == std::errc::result_out_of_range) fail(position, "number out of range", shown);
  if (error != std::errc() || end == first) fail(position, "expected a number", shown);
  if (!std::isfinite(value)) fail(position, "expected a finite number", shown);
  rest = std::string_view(end, static_cast<std::size_t>(last - end));
  return value;
}

const char* kind_name(Kind kind) {
  switch (kind) {
    case Kind::length:
      return "a length (m, cm, mm, um)";
    case Kind::image:
      return "an image length (m, cm, mm, um)";
    case Kind::angle:
      return "an angle (deg, gon, rad, mrad, arcsec, arcmin or D:M:S)";
    case Kind::time:
      return "a time (s)";
    case Kind::velocity:
      return "a velocity (m/s, cm/s, mm/s, um/s)";
    case Kind::angular_rate:
      return "an angular rate (deg/s, gon/s, rad/s, mrad/s, arcsec/s, arcmin/s)";
    case Kind::ratio:
      return "a plain number without unit";
    case Kind::per_image_1:
      return "a plain number in image units^-1, without unit";
    case Kind::per_image_2:
      return "a plain number in image units^-2, without unit";
    case Kind::per_image_4:
      return "a plain number in image units^-4, without unit";
    case Kind::per_image_6:
      return "a plain number in image units^-6, without unit";
  }
  return "";
}

// `unit` with a "/s" suffix removed; nullopt when it has none.
std::optional<std::string_view> per_second(std::string_view unit) {
  constexpr std::string_view suffix = "/s";
  if (unit.size() <= suffix.size() || !unit.ends_with(suffix)) return std::nullopt;
  return unit.substr(0, unit.size() - suffix.size());
}

std::optional<double> unit_factor(std::string_view unit, Kind kind, const Units& units) {
  const bool plain = unit.empty();
  switch (kind) {
    case Kind::length:
      return plain ? units.length_m : length_unit_m(unit);
    case Kind::image:
      return plain ? units.image_m : length_unit_m(unit);
    case Kind::angle:
      return plain ? units.angle_rad : angle_unit_rad(unit);
    case Kind::time:
      return plain ? units.time_s : time_unit_s(unit);
    case Kind::velocity: {
      if (plain) return units.length_m / units.time_s;
      const auto base = per_second(unit);
      return base ? length_unit_m(*base) : std::nullopt;
    }
    case Kind::angular_rate: {
      if (plain) return units.angle_rad / units.time_s;
      const auto base = per_second(unit);
      return base ? angle_unit_rad(*base) : std::nullopt;
    }
    case Kind::ratio:
      return plain ? std::optional(1.0) : std::nullopt;
    case Kind::per_image_1:
      return plain ? std::optional(1.0 / units.image_m) : std::nullopt;
    case Kind::per_image_2:
      return plain ? std::optional(std::pow(units.image_m, -2)) : std::nullopt;
    case Kind::per_image_4:
      return plain ? std::optional(std::pow(units.image_m, -4)) : std::nullopt;
    case Kind::per_image_6:
      return plain ? std::optional(std::pow(units.image_m, -6)) : std::nullopt;
  }
  return std::nullopt;
}

// Unsigned integer digits only, as used in D:M:S.
int dms_integer(std::string_view text, std::string_view shown, const SourcePosition& position) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || !is_digit(text.front()) || error != std::errc() ||
      end != text.data() + text.size()) {
    fail(position, "expected an angle D:M:S with integer degrees and minutes", shown);
  }
  return value;
}

// One component as written: a number with its unit, a D:M:S angle, or `-`.
struct Component {
  std::string_view text;
  bool missing = false;
  bool dms = false;
  double number = 0;      // the number before the unit; for D:M:S the angle in rad
  std::string_view unit;  // as written, possibly empty
};

Component parse_dms(std::string_view text, const SourcePosition& position) {
  std::string_view body = text;
  double sign = 1;
  if (!body.empty() && (body.front() == '-' || body.front() == '+')) {
    if (body.front() == '-') sign = -1;
    body.remove_prefix(1);
  }
  const std::size_t first_colon = body.find(':');
  const std::size_t second_colon = body.find(':', first_colon + 1);
  if (second_colon == std::string_view::npos || body.find(':', second_colon + 1) != body.npos) {
    fail(position, "expected an angle D:M:S", text);
  }
  const int degrees = dms_integer(body.substr(0, first_colon), text, position);
  const int minutes =
      dms_integer(body.substr(first_colon + 1, second_colon - first_colon - 1), text, position);
  const std::string_view seconds_text = body.substr(second_colon + 1);
  if (seconds_text.empty() || !(is_digit(seconds_text.front()) || seconds_text.front() == '.')) {
    fail(position, "expected an angle D:M:S with decimal seconds", text);
  }
  std::string_view rest;
  const double seconds = leading_number(seconds_text, text, position, rest);
  if (!rest.empty()) fail(position, "an angle D:M:S takes no unit", text);
  if (minutes >= 60) fail(position, "minutes of a D:M:S angle must be below 60", text);
  if (seconds >= 60) fail(position, "seconds of a D:M:S angle must be below 60", text);
  Component component;
  component.text = text;
  component.dms = true;
  component.number = sign * (degrees + minutes / 60.0 + seconds / 3600.0) * (kPi / 180.0);
  return component;
}

Component parse_component(std::string_view text, Kind kind, const SourcePosition& position,
                          bool allow_missing) {
  if (text.empty()) fail(position, "expected a value, got an empty field", text);
  if (text == "-") {
    if (!allow_missing) fail(position, "'-' (not observed) is not allowed here", text);
    Component missing;
    missing.text = text;
    missing.missing = true;
    return missing;
  }
  if (text.find(':') != std::string_view::npos) {
    if (kind != Kind::angle) {
      fail(position, std::string("D:M:S is only for angles; expected ") + kind_name(kind), text);
    }
    return parse_dms(text, position);
  }
  Component component;
  component.text = text;
  component.number = leading_number(text, text, position, component.unit);
  if (!component.unit.empty()) {
    const char next = component.unit.front();
    if (next == ',')
      fail(position, "expected one value (decimals take a point, not a comma)", text);
    if (is_digit(next) || next == '.' || next == '+' || next == '-') {
      fail(position, "expected a number", text);
    }
  }
  return component;
}

// `shown` is the text that carries the unit, for messages.
double to_si(const Component& component, std::string_view unit, std::string_view shown, Kind kind,
             const Units& units, const SourcePosition& position) {
  if (component.dms) return component.number;
  const auto factor = unit_factor(unit, kind, units);
  if (!factor) {
    fail(position,
         std::string("unknown unit '") + std::string(unit) + "': expected " + kind_name(kind),
         shown);
  }
  const double value = component.number * *factor;
  if (!std::isfinite(value)) fail(position, "number out of range", component.text);
  return value;
}

}  // namespace

std::optional<double> length_unit_m(std::string_view unit) {
  if (unit == "m") return 1.0;
  if (unit == "mm") return 1e-3;
  if (unit == "cm") return 1e-2;
  if (unit == "um") return 1e-6;
  return std::nullopt;
}

std::optional<double> angle_unit_rad(std::string_view unit) {
  if (unit == "deg") return kPi / 180.0;
  if (unit == "gon") return kPi / 200.0;
  if (unit == "rad") return 1.0;
  if (unit == "mrad") return 1e-3;
  if (unit == "arcsec") return kPi / 648000.0;
  if (unit == "arcmin") return kPi / 10800.0;
  return std::nullopt;
}

std::optional<double> time_unit_s(std::string_view unit) {
  if (unit == "s") return 1.0;
  return std::nullopt;
}

double parse_number(std::string_view text, const SourcePosition& position) {
  std::string_view rest;
  const double value = leading_number(text, text, position, rest);
  if (!rest.empty()) fail(position, "expected a plain number", text);
  return value;
}

int parse_integer(std::string_view text, const SourcePosition& position) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;
  int value = 0;
  const auto [end, error] = std::from_chars(first, last, value);
  if (error == std::errc::result_out_of_range) fail(position, "integer out of range", text);
  if (error != std::errc() || end != last || first == last) {
    fail(position, "expected an integer", text);
  }
  return value;
}

double parse_quantity(std::string_view text, Kind kind, const Units& units,
                      const SourcePosition& position) {
  const Component component = parse_component(text, kind, position, false);
  return to_si(component, component.unit, component.text, kind, units, position);
}

std::optional<double> parse_observed_quantity(std::string_view text, Kind kind, const Units& units,
                                              const SourcePosition& position) {
  const Component component = parse_component(text, kind, position, true);
  if (component.missing) return std::nullopt;
  return to_si(component, component.unit, component.text, kind, units, position);
}

void parse_vector(std::string_view text, std::span<const Kind> kinds, const Units& units,
                  const SourcePosition& position, bool allow_missing,
                  std::span<std::optional<double>> values) {
  std::array<std::string_view, kMaxVectorSize> parts;
  std::size_t count = 0;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    if (count == kinds.size() || count == kMaxVectorSize) {
      fail(position,
           "expected " + std::to_string(kinds.size()) + " comma-separated values or one value",
           text);
    }
    parts[count++] = text.substr(start, comma == text.npos ? text.npos : comma - start);
    if (comma == text.npos) break;
    start = comma + 1;
  }
  if (count != 1 && count != kinds.size()) {
    fail(position,
         "expected " + std::to_string(kinds.size()) + " comma-separated values or one value", text);
  }
  if (count == 1) {
    // One value for every component, converted with each component's kind.
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      const Component one = parse_component(parts[0], kinds[i], position, allow_missing);
      values[i] = one.missing
                      ? std::nullopt
                      : std::optional(to_si(one, one.unit, one.text, kinds[i], units, position));
    }
    return;
  }
  std::array<Component, kMaxVectorSize> components;
  for (std::size_t i = 0; i < count; ++i) {
    components[i] = parse_component(parts[i], kinds[i], position, allow_missing);
  }
  for (std::size_t i = 0; i < count; ++i) {
    const Component& component = components[i];
    if (component.missing) {
      values[i] = std::nullopt;
      continue;
    }
    std::size_t carrier = i;  // the component whose unit applies
    if (component.unit.empty() && !component.dms) {
      for (std::size_t j = i + 1; j < count; ++j) {
        if (kinds[j] == kinds[i]) carrier = j;
      }
      if (components[carrier].dms) carrier = i;
    }
    values[i] = to_si(component, components[carrier].unit, components[carrier].text, kinds[i],
                      units, position);
  }
}

}  // namespace alidade::io
