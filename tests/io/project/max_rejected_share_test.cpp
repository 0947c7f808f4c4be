// The adjust record's max_rejected_share= (docs/project-format.md): read as
// a plain share, 0 < S <= 1, the default 0.2 when absent; a value out of
// range fails at file:line naming the token; the project writer writes a
// share other than the default back, and the project reads back to it.
#include "alidade/io/project/project_parser.hpp"
#include "alidade/io/project/project_writer.hpp"

#include "alidade/models/input_error.hpp"

#include <catch2/catch.hpp>

#include <sstream>
#include <string>

using alidade::io::parse_project_text;
using alidade::models::Block;

namespace {

const std::string kPrelude =
    "camera rmk c=153.0\nmount m1 camera=rmk\nphoto 1001 mount=m1 t=0\npoint p1\n";

std::string error_of(const std::string& text) {
  try {
    parse_project_text(text, "test.adj");
  } catch (const alidade::models::InputError& error) {
    return error.what();
  }
  return {};
}

std::string written(const Block& block) {
  std::ostringstream out;
  alidade::io::write_project(block, out);
  return out.str();
}

}  // namespace

TEST_CASE("adjust max_rejected_share= is read, defaults to 0.2 and round-trips") {
  const Block given = parse_project_text(kPrelude + "adjust max_rejected_share=0.5\n", "test.adj");
  CHECK(given.adjust.max_rejected_share == 0.5);
  CHECK(parse_project_text(kPrelude, "test.adj").adjust.max_rejected_share == 0.2);
  const std::string text = written(given);
  CHECK_THAT(text, Catch::Contains(" max_rejected_share=0.5\n"));
  CHECK(parse_project_text(text, "written.adj").adjust.max_rejected_share == 0.5);
  CHECK_THAT(written(parse_project_text(kPrelude, "test.adj")), !Catch::Contains("max_rejected"));
}

TEST_CASE("adjust max_rejected_share= out of 0 < S <= 1 fails at file:line naming the token") {
  for (const std::string token :
       {"max_rejected_share=0", "max_rejected_share=1.5", "max_rejected_share=-0.1"}) {
    INFO(token);
    const std::string message = error_of(kPrelude + "adjust " + token + "\n");
    CHECK_THAT(message, Catch::StartsWith("test.adj:5: expected max_rejected_share above 0 and at "
                                          "most 1") &&
                            Catch::Contains("(got '" + token + "')"));
  }
}
