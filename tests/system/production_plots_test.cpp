// The plots a production photogrammetrist reads, on examples/calibration
// (8 strips at two flying heights, 4 control and 6 check points): the block
// layout names every strip at its start, the first and last photo of every
// strip and every control and check point, tells the two flying heights
// apart, and the GPS and IMU plots draw a line and a sigma band per strip
// and component. Counted against the project itself (its strip, photo and
// point records), structurally (elements and labels).
#include "alidade/io/project/project_parser.hpp"
#include "alidade/io/report/svg_plots.hpp"
#include "alidade/models/pipeline/adjust_block.hpp"
#include "text_file_search.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

using namespace alidade;
namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& file) {
  return alidade::testing::read_text(file);
}

int count(const std::string& text, const std::string& part) {
  return alidade::testing::count_occurrences(text, part);
}

}  // namespace

TEST_CASE("production plots: the calibration block's layout and sensor residuals",
          "[system][plots]") {
  const std::string project =
      std::string(ALIDADE_SOURCE_DIR) + "/examples/calibration/calibration.adj";
  models::AdjustOptions options;
  options.threads = 2;
  const models::AdjustmentResult result = models::adjust_block(io::parse_project(project), options);
  const fs::path dir = fs::temp_directory_path() / "alidade_production_plots_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  io::write_plots(result, dir);

  const std::string layout = read(dir / "block_layout.svg");
  const auto strips = static_cast<int>(result.block.strips.size());
  REQUIRE(strips == 8);
  CHECK(count(layout, "class=\"strip-line\"") == strips);
  CHECK(count(layout, "class=\"strip-label\"") == strips);
  CHECK(count(layout, "class=\"photo-label\"") == 2 * strips);
  for (const auto& strip : result.block.strips) CHECK(count(layout, ">" + strip.id + "<") == 1);
  // The first and last photo of strip f1s1 (photos numbered in flight order).
  CHECK(count(layout, ">f1s1_01<") == 1);
  CHECK(count(layout, ">f1s1_08<") == 1);
  CHECK(count(layout, ">f1s1_04<") == 0);
  for (const char* point : {"c1", "c2", "c3", "c4", "k1", "k2", "k3", "k4", "k5", "k6"})
    CHECK(count(layout, std::string(">") + point + "<") == 1);
  CHECK(count(layout, "class=\"control\"") == 4);
  CHECK(count(layout, "class=\"check\"") == 6);
  CHECK(count(layout, "class=\"footprint\"") == static_cast<int>(result.block.photos.size()));
  CHECK(count(layout, "class=\"height-legend\"") == 2);  // 1:5000 and 1:10000
  CHECK(count(layout, "class=\"ray\"") == 0);

  for (const char* plot : {"gps_residuals.svg", "attitude_residuals.svg"}) {
    INFO(plot);
    const std::string svg = read(dir / plot);
    CHECK(count(svg, "class=\"strip\"") == 3 * strips);
    CHECK(count(svg, "class=\"sigma-band\"") == 3 * strips);
    CHECK(count(svg, "class=\"strip-label\"") == strips);
  }
}
