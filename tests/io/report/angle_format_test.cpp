// Tests of io/report/angle_format: D M S text as in the ICC paper's Table 2.
#include "alidade/io/report/angle_format.hpp"

#include "io/report/hand_built_result.hpp"

#include <catch2/catch.hpp>

#include <stdexcept>

using namespace alidade;
using namespace alidade::io;
using alidade::test::rad_from_arcsec;
using alidade::test::rad_from_dms;

TEST_CASE("format_dms writes the ICC paper's boresight angles") {
  CHECK(format_dms(rad_from_dms(0, 4, 25.57)) == "0° 4' 25.57\"");
  CHECK(format_dms(-rad_from_dms(0, 1, 52.35)) == "-0° 1' 52.35\"");
  CHECK(format_dms(rad_from_dms(180, 1, 14.64)) == "180° 1' 14.64\"");
  CHECK(format_dms(rad_from_dms(179, 49, 21.521), 3) == "179° 49' 21.521\"");
  CHECK(format_dms(-rad_from_dms(0, 15, 35), 0) == "-0° 15' 35\"");
}

TEST_CASE("format_dms rounds once, carrying into minutes and degrees") {
  CHECK(format_dms(rad_from_dms(179, 59, 59.999), 2) == "180° 0' 0.00\"");
  CHECK(format_dms(rad_from_dms(179, 59, 59.999), 3) == "179° 59' 59.999\"");
  CHECK(format_dms(-rad_from_dms(0, 59, 59.996), 2) == "-1° 0' 0.00\"");
  CHECK(format_dms(rad_from_dms(0, 0, 5.05), 2) == "0° 0' 5.05\"");
  CHECK(format_dms(rad_from_dms(0, 0, 0.5), 0) == "0° 0' 1\"");
}

TEST_CASE("format_dms gives no sign to an angle that rounds to zero") {
  CHECK(format_dms(-rad_from_arcsec(0.001), 2) == "0° 0' 0.00\"");
  CHECK(format_dms(0.0) == "0° 0' 0.00\"");
}

TEST_CASE("format_dms rejects decimals outside 0..9") {
  CHECK_THROWS_AS(format_dms(0.1, -1), std::invalid_argument);
  CHECK_THROWS_AS(format_dms(0.1, 10), std::invalid_argument);
}

TEST_CASE("format_arcsec writes sigmas in arc-seconds") {
  CHECK(format_arcsec(rad_from_arcsec(2.12)) == "2.12\"");
  CHECK(format_arcsec(rad_from_arcsec(1.2), 1) == "1.2\"");
  CHECK(arcsec_from_rad(rad_from_dms(1, 0, 0)) == Approx(3600.0));
}
