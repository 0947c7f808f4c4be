// Tests of io/project/quantity: numbers, units, D:M:S, vectors, `-`.
#include "alidade/io/project/quantity.hpp"

#include "alidade/models/input_error.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <numbers>
#include <optional>
#include <string>

using namespace alidade;
using namespace alidade::io;

namespace {

const std::string kFile = "q.adj";
const SourcePosition kAt{&kFile, 3};
constexpr double kDeg = std::numbers::pi / 180.0;

Catch::Detail::Approx exactly(double value) {
  return Approx(value).epsilon(1e-13).margin(1e-16);
}

template <class F>
std::string error_of(F&& parse) {
  try {
    parse();
  } catch (const alidade::models::InputError& error) {
    return error.what();
  }
  FAIL("no InputError");
  return {};
}

double q(std::string_view text, Kind kind, Units units = {}) {
  return parse_quantity(text, kind, units, kAt);
}

}  // namespace

TEST_CASE("quantity: numbers and their errors") {
  CHECK(parse_number("1.5e3", kAt) == 1500);
  CHECK(parse_number("+.5", kAt) == 0.5);
  CHECK(parse_number("-2", kAt) == -2);
  CHECK(parse_integer("+12", kAt) == 12);
  for (const char* bad : {"nan", "inf", "-inf", "infinity", "NAN"}) {
    CHECK_THAT(
        error_of([&] { parse_number(bad, kAt); }),
        Catch::StartsWith("q.adj:3: expected a finite number (got '" + std::string(bad) + "')"));
  }
  CHECK_THAT(error_of([&] { parse_number("1e400", kAt); }), Catch::Contains("out of range"));
  CHECK_THAT(error_of([&] { parse_number("+-1", kAt); }), Catch::Contains("expected a number"));
  CHECK_THAT(error_of([&] { parse_number("", kAt); }), Catch::Contains("expected a number"));
  CHECK_THAT(error_of([&] { parse_number("0x10", kAt); }), Catch::Contains("(got '0x10')"));
  CHECK_THAT(error_of([&] { parse_integer("1.5", kAt); }), Catch::Contains("expected an integer"));
  CHECK_THAT(error_of([&] { parse_integer("99999999999", kAt); }), Catch::Contains("out of range"));
}

TEST_CASE("quantity: units of every kind and defaults") {
  CHECK(q("2", Kind::length) == 2);
  CHECK(q("2cm", Kind::length) == exactly(0.02));
  CHECK(q("2", Kind::image) == exactly(0.002));
  CHECK(q("2um", Kind::image) == exactly(2e-6));
  CHECK(q("90", Kind::angle) == exactly(std::numbers::pi / 2));
  CHECK(q("100gon", Kind::angle) == exactly(std::numbers::pi / 2));
  CHECK(q("3600arcsec", Kind::angle) == exactly(kDeg));
  CHECK(q("60arcmin", Kind::angle) == exactly(kDeg));
  CHECK(q("5s", Kind::time) == 5);
  CHECK(q("2cm/s", Kind::velocity) == exactly(0.02));
  CHECK(q("2", Kind::velocity, Units{.length_m = 0.01}) == exactly(0.02));
  CHECK(q("1deg/s", Kind::angular_rate) == exactly(kDeg));
  CHECK(q("1e-5", Kind::per_image_2) == exactly(10.0));  // mm^-2 -> m^-2
  CHECK(q("1e-6", Kind::per_image_1) == exactly(1e-3));
  CHECK(q("1", Kind::per_image_6, Units{.image_m = 1e-6}) == exactly(1e36));
  CHECK_THAT(
      error_of([] { q("2deg", Kind::length); }),
      Catch::Contains("unknown unit 'deg': expected a length") && Catch::Contains("(got '2deg')"));
  CHECK_THAT(error_of([] { q("2m", Kind::ratio); }), Catch::Contains("plain number"));
  CHECK_THAT(error_of([] { q("2m/h", Kind::velocity); }), Catch::Contains("unknown unit 'm/h'"));
  CHECK_THAT(error_of([] { q("2 m", Kind::length); }), Catch::Contains("unknown unit ' m'"));
  CHECK_THAT(error_of([] { q("-", Kind::length); }), Catch::Contains("not allowed here"));
  CHECK_THAT(error_of([] { q("1e300", Kind::per_image_6); }), Catch::Contains("out of range"));
  CHECK_FALSE(parse_observed_quantity("-", Kind::length, {}, kAt));
  CHECK(*parse_observed_quantity("-1", Kind::length, {}, kAt) == -1);
}

TEST_CASE("quantity: D:M:S") {
  CHECK(q("-0:04:25.57", Kind::angle) == exactly(-(4.0 / 60 + 25.57 / 3600) * kDeg));
  CHECK(q("12:00:00", Kind::angle, Units{.angle_rad = 1}) == exactly(12 * kDeg));
  CHECK(q("0:0:59.999", Kind::angle) == exactly(59.999 / 3600 * kDeg));
  for (const char* bad : {"1:60:0", "1:0:60", "1:2", "1:2:3:4", "a:0:0", "1:-2:3", "1:2:3deg",
                          "1.5:0:0", "1::3", "1:2:", "--1:2:3"}) {
    CHECK_THAT(
        error_of([&] { q(bad, Kind::angle); }),
        Catch::StartsWith("q.adj:3: ") && Catch::Contains("(got '" + std::string(bad) + "')"));
  }
  CHECK_THAT(error_of([] { q("1:2:3", Kind::time); }), Catch::Contains("only for angles"));
}

TEST_CASE("quantity: vectors") {
  const auto v = parse_uniform_vector<3>("5,6,7cm", Kind::length, {}, kAt);
  CHECK(v[0] == exactly(0.05));
  CHECK(v[2] == exactly(0.07));
  const auto one = parse_uniform_vector<3>("4mm", Kind::length, {}, kAt);
  CHECK(one[1] == exactly(0.004));
  const auto own = parse_uniform_vector<3>("1m,2,3mm", Kind::length, {}, kAt);
  CHECK(own[0] == 1);
  CHECK(own[1] == exactly(0.002));
  const std::array<Kind, 4> mixed{Kind::length, Kind::length, Kind::angle, Kind::angle};
  std::array<std::optional<double>, 4> values;
  parse_vector("1,2cm,-,0:30:00", mixed, {}, kAt, true, values);
  CHECK(*values[0] == exactly(0.01));
  CHECK(*values[1] == exactly(0.02));
  CHECK_FALSE(values[2]);
  CHECK(*values[3] == exactly(0.5 * kDeg));
  for (const char* bad : {"1,2", "1,2,3,4", "1,,3", "1,2,", ",1,2"}) {
    CHECK_THAT(error_of([&] { parse_uniform_vector<3>(bad, Kind::length, {}, kAt); }),
               Catch::StartsWith("q.adj:3: "));
  }
  CHECK_THAT(error_of([] { parse_uniform_vector<3>("1,-,3", Kind::length, {}, kAt); }),
             Catch::Contains("not allowed here"));
  CHECK_THAT(error_of([] { parse_uniform_vector<3>("1,2,3deg", Kind::length, {}, kAt); }),
             Catch::Contains("(got '3deg')"));
}

TEST_CASE("quantity: unit names for the units record") {
  CHECK(*length_unit_m("um") == 1e-6);
  CHECK_FALSE(length_unit_m("km"));
  CHECK(*angle_unit_rad("gon") == exactly(std::numbers::pi / 200));
  CHECK_FALSE(angle_unit_rad("degree"));
  CHECK(*time_unit_s("s") == 1);
  CHECK_FALSE(time_unit_s("min"));
}
