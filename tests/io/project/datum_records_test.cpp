// Tests of the datum records (docs/project-format.md "Datum"): `fix NAME...`
// and `datum free [points=all|ID,...]` read into Block::fixes and
// Block::free_network, `estimate photo.ID sigma.photo.ID=...` read per
// component in SI units, all written back by the project writer; malformed
// records are InputErrors naming file:line and the token.
#include "alidade/io/project/project_parser.hpp"
#include "alidade/io/project/project_writer.hpp"

#include "alidade/models/input_error.hpp"

#include <catch2/catch.hpp>

#include <numbers>
#include <sstream>
#include <string>

using alidade::io::parse_project_text;
using alidade::models::InputError;

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_project_text(text, "t.adj");
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST_CASE("datum records: fix and datum free are read and written back", "[project]") {
  const auto block = parse_project_text(
      "fix photo.IMG_0087 photo.IMG_0105.Y\nfix point.p7.Z\ndatum free points=p1,p2,p3\n", "t.adj");
  REQUIRE(block.fixes.size() == 3);
  CHECK(block.fixes[0].name == "photo.IMG_0087");
  CHECK(block.fixes[1].name == "photo.IMG_0105.Y");
  CHECK(block.fixes[2].name == "point.p7.Z");
  CHECK(block.fixes[2].where.line == 2);
  CHECK(block.free_network.free);
  CHECK(block.free_network.points == std::vector<std::string>{"p1", "p2", "p3"});
  CHECK(block.free_network.where.line == 3);
  CHECK(parse_project_text("datum free\n", "t.adj").free_network.points.empty());
  CHECK(parse_project_text("datum free points=all\n", "t.adj").free_network.points.empty());

  std::ostringstream written;
  alidade::io::write_project(block, written);
  const auto again = parse_project_text(written.str(), "w.adj");
  REQUIRE(again.fixes.size() == 3);
  CHECK(again.fixes[1].name == "photo.IMG_0105.Y");
  CHECK(again.free_network.points == block.free_network.points);
}

TEST_CASE("datum records: photo and point priors are read per component in SI units", "[project]") {
  const auto block = parse_project_text(
      "estimate photo.1001 sigma.photo.1001=1,1,2m,10,10,20arcsec\n"
      "estimate point.p7 sigma.point.p7=5mm\n",
      "t.adj");
  REQUIRE(block.estimates.size() == 9);
  CHECK(block.estimates[2].name == "photo.1001.Z");
  CHECK(*block.estimates[2].sigma == Approx(2.0));
  CHECK(block.estimates[5].name == "photo.1001.kappa");
  // 20 arcsec = 20 / 3600 deg in radians.
  CHECK(*block.estimates[5].sigma == Approx(20.0 / 3600 * std::numbers::pi / 180));
  CHECK(block.estimates[8].name == "point.p7.Z");
  CHECK(*block.estimates[8].sigma == Approx(0.005));
}

TEST_CASE("datum records: malformed fix and datum records name their line and token", "[project]") {
  const std::string wrong_name = error_of("title x\nfix camera.cam.c\n");
  CHECK(wrong_name.find("t.adj:2:") != std::string::npos);
  CHECK(wrong_name.find("camera.cam.c") != std::string::npos);
  CHECK(error_of("fix\n").find("t.adj:1:") != std::string::npos);
  CHECK(error_of("datum fixed\n").find("fixed") != std::string::npos);
  CHECK(error_of("datum free\ndatum free\n").find("t.adj:2:") != std::string::npos);
  CHECK(error_of("datum free points=p1,p1\n").find("listed twice") != std::string::npos);
  CHECK(error_of("datum free scale=on\n").find("scale") != std::string::npos);
}
