// Tests of io/report/svg_plots_canvas: ticks, tick labels, panels, escaping, atomic writes.
#include "alidade/io/report/svg_plots_canvas.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace alidade;
using namespace alidade::io::svg;

TEST_CASE("nice_ticks steps by 1, 2 or 5 times a power of ten") {
  CHECK(nice_ticks(0, 10, 5) == std::vector<double>{0, 2, 4, 6, 8, 10});
  CHECK(nice_ticks(-110, 110, 5) == std::vector<double>{-100, -50, 0, 50, 100});
  const auto fine = nice_ticks(0.0, 0.3, 3);
  REQUIRE(fine.size() == 4);
  CHECK(fine[1] == Approx(0.1));
  CHECK(nice_ticks(5, 5, 4) == std::vector<double>{5});
}

TEST_CASE("tick_label has the decimals of the step and no exponent") {
  CHECK(tick_label(4600800, 200) == "4600800");
  CHECK(tick_label(0.2, 0.1) == "0.2");
  CHECK(tick_label(-0.05, 0.05) == "-0.05");
}

TEST_CASE("a panel maps data to pixels with y up, and equal_scale keeps the data inside") {
  Panel p{100, 50, 400, 200, 0, 10, -1, 1};
  CHECK(p.px(0) == Approx(100));
  CHECK(p.px(10) == Approx(500));
  CHECK(p.py(1) == Approx(50));
  CHECK(p.py(-1) == Approx(250));
  p.equal_scale();
  CHECK((p.x1 - p.x0) / p.width == Approx((p.y1 - p.y0) / p.height));
  CHECK(p.x0 <= 0);
  CHECK(p.x1 >= 10);
}

TEST_CASE("escape replaces the XML special characters") {
  CHECK(escape("a < b & \"c\" > d") == "a &lt; b &amp; &quot;c&quot; &gt; d");
}

TEST_CASE("write_atomic leaves the file and no temporary") {
  const auto dir = std::filesystem::temp_directory_path() / "alidade_svg_canvas_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  write_atomic(dir / "a.svg", Document(10, 10, "T").str());
  std::ifstream in(dir / "a.svg");
  std::stringstream s;
  s << in.rdbuf();
  CHECK(s.str().find("<svg xmlns") != std::string::npos);
  CHECK(s.str().find(">T</text>") != std::string::npos);
  CHECK(std::distance(std::filesystem::directory_iterator(dir), {}) == 1);
}
