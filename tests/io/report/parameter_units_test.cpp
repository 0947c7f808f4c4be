// Tests of io/report/parameter_units: values of named parameters as written
// on the command line of `alidade test`, and their display units. The
// expected SI values are the unit definitions written out (1" = pi / 648000
// rad), not the parser's tables.
#include "alidade/io/report/parameter_units.hpp"

#include "alidade/models/input_error.hpp"

#include <catch2/catch.hpp>

#include <numbers>
#include <string>

using namespace alidade;
using namespace alidade::io;

namespace {

constexpr double kRadPerArcsec = std::numbers::pi / 648000;

double parse(const std::string& name, const std::string& text) {
  static const std::string where = "hypothesis";
  return parse_parameter_value(name, text, {&where, 0});
}

}  // namespace

TEST_CASE("parse_parameter_value reads angles, rates and lengths with their units") {
  CHECK(parse("mount.m1.boresight.omega", "120arcsec") ==
        Approx(120 * kRadPerArcsec).epsilon(1e-14));
  CHECK(parse("mount.m1.boresight.kappa", "-0:04:25.57") ==
        Approx(-(4 * 60 + 25.57) * kRadPerArcsec).epsilon(1e-14));
  CHECK(parse("imu_drift.s1.rate.heading", "2arcsec/s") ==
        Approx(2 * kRadPerArcsec).epsilon(1e-14));
  CHECK(parse("camera.dmc.c", "153.02mm") == Approx(0.15302).epsilon(1e-14));
  CHECK(parse("mount.m1.lever.z", "125cm") == Approx(1.25).epsilon(1e-14));
  CHECK(parse("mount.m1.sync", "0.002s") == 0.002);
}

TEST_CASE("parse_parameter_value takes a plain number in SI units") {
  CHECK(parse("mount.m1.boresight.omega", "0.001") == 0.001);
  CHECK(parse("camera.dmc.c", "0.15302") == 0.15302);
  CHECK(parse("datum.scale", "2e-6") == 2e-6);
}

TEST_CASE("parse_parameter_value rejects a unit of another kind or no number") {
  CHECK_THROWS_AS(parse("mount.m1.boresight.omega", "3mm"), models::InputError);
  CHECK_THROWS_AS(parse("camera.dmc.c", "2arcsec"), models::InputError);
  CHECK_THROWS_AS(parse("mount.m1.lever.z", "abc"), models::InputError);
  CHECK_THROWS_AS(parse("mount.m1.lever.z", ""), models::InputError);
}

TEST_CASE("display_unit shows angles in arc-seconds, c in mm and Ebner terms in um") {
  CHECK(display_unit("mount.m1.boresight.phi").per_si == Approx(1 / kRadPerArcsec));
  CHECK(display_unit("mount.m1.boresight.phi").unit == "\"");
  CHECK(display_unit("imu_drift.block.rate.heading").unit == "\"/s");
  CHECK(display_unit("camera.dmc.c").per_si == 1e3);
  CHECK(display_unit("camera.dmc.c").unit == " mm");
  CHECK(display_unit("camera.dmc.b3").per_si == 1e6);
  CHECK(display_unit("camera.dmc.b3").unit == " um");
  CHECK(display_unit("mount.m1.lever.x").unit == " m");
  CHECK(display_unit("datum.scale").unit == "");
}
