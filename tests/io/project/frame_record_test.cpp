// Tests of the frame record's map-frame model (docs/project-format.md
// "frame", docs/map-frames.md): `frame utm ZONE [model=rigorous|plane]` is
// read into Frame::utm_model, written back by the project writer, and a
// wrong value or a model= on another frame is an InputError at its token.
#include "alidade/io/project/project_parser.hpp"
#include "alidade/io/project/project_writer.hpp"

#include "alidade/models/input_error.hpp"

#include <catch2/catch.hpp>

#include <sstream>
#include <string>

using alidade::io::parse_project_text;
using alidade::models::InputError;
using alidade::models::UtmModel;

TEST_CASE("frame record: utm model rigorous by default, plane on request, written back",
          "[project]") {
  CHECK(parse_project_text("frame utm 31N\n", "t.adj").frame.utm_model == UtmModel::rigorous);
  CHECK(parse_project_text("frame utm 31N model=rigorous\n", "t.adj").frame.utm_model ==
        UtmModel::rigorous);
  const auto plane = parse_project_text("frame utm 31N model=plane\n", "t.adj");
  CHECK(plane.frame.utm_model == UtmModel::plane);

  std::ostringstream written;
  alidade::io::write_project(plane, written);
  CHECK(written.str().find("frame utm 31N model=plane\n") != std::string::npos);
  CHECK(parse_project_text(written.str(), "t.adj").frame.utm_model == UtmModel::plane);
  std::ostringstream rigorous;
  alidade::io::write_project(parse_project_text("frame utm 31N\n", "t.adj"), rigorous);
  CHECK(rigorous.str().find("frame utm 31N\n") != std::string::npos);
}

TEST_CASE("frame record: a wrong model is an InputError at its token", "[project]") {
  const auto message = [](const std::string& text) {
    try {
      parse_project_text(text, "t.adj");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(message("frame utm 31N model=sphere\n").find("model=sphere") != std::string::npos);
  CHECK(message("frame geocentric model=plane\n").find("model=plane") != std::string::npos);
}
