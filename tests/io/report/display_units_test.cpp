// The display units: each quantity kind's unit and its conversion from SI,
// and the observation kinds' residuals shown in them (um, m, arcsec).
#include "alidade/io/report/display_units.hpp"
#include "alidade/models/observations/observation_kind.hpp"

#include <catch2/catch.hpp>

#include <numbers>

using namespace alidade;
using models::ObservationKind;
using models::Quantity;

// 1 arcsec = pi / 648000 rad, 1 um = 1e-6 m; relative 1e-15 covers the
// rounding of the two products.
constexpr double kArcsecRad = std::numbers::pi / 648000;

TEST_CASE("display units: SI values in the display unit of their quantity") {
  CHECK(io::to_display(Quantity::angle, kArcsecRad) == Approx(1.0).epsilon(1e-15));
  CHECK(io::to_display(Quantity::angular_rate, 2 * kArcsecRad) == Approx(2.0).epsilon(1e-15));
  CHECK(io::to_display(Quantity::image_length, 0.153) == Approx(153.0).epsilon(1e-15));
  CHECK(io::to_display(Quantity::image_correction, 2.5e-6) == Approx(2.5).epsilon(1e-15));
  CHECK(io::to_display(Quantity::per_image_2, 1.0) == Approx(1e-6).epsilon(1e-15));
  CHECK(io::to_display(Quantity::scale, 3e-6) == Approx(3.0).epsilon(1e-15));
  CHECK(io::to_display(Quantity::length, 0.125) == 0.125);
  CHECK(io::display_unit(Quantity::angle).name == "arcsec");
  CHECK(io::display_unit(Quantity::angle).unit == "\"");
  CHECK(io::display_unit(Quantity::per_image_6).name == "mm^-6");
  CHECK(io::display_unit(Quantity::velocity).unit == " m/s");
}

TEST_CASE("display units: angles convert as arcsec_from_rad does, to the last bit") {
  for (const double x : {1e-7, 0.0012878, -5.4468e-4, 3.0})
    CHECK(io::to_display(Quantity::angle, x) == io::arcsec_from_rad(x));
}

TEST_CASE("display units: the observation kinds' residuals in um, m and arcsec") {
  const auto shown = [](ObservationKind kind, double si) {
    return io::to_display(models::describe(kind).unit, si);
  };
  CHECK(shown(ObservationKind::imu, kArcsecRad) == Approx(1.0).epsilon(1e-15));
  CHECK(shown(ObservationKind::image, 2.5e-6) == Approx(2.5).epsilon(1e-15));
  CHECK(shown(ObservationKind::gps, 0.125) == 0.125);
  CHECK(shown(ObservationKind::control, 0.125) == 0.125);
  CHECK(io::display_unit(models::describe(ObservationKind::image).unit).name == "um");
}
