// A free network as a user writes it: the close-range block written as a
// project with `datum free` and a self-calibration, read back, adjusted, and
// the datum reported in report.txt and result.json (docs/results.md). The
// reference is the same block adjusted with one photo and one coordinate
// fixed (the datum-invariant sigma0 and calibration, as in
// free_network_test.cpp).
#include "alidade/io/project/project_parser.hpp"
#include "alidade/io/project/project_writer.hpp"
#include "alidade/io/report/report_text.hpp"
#include "alidade/io/report/result_json.hpp"
#include "alidade/models/pipeline/adjust_block.hpp"
#include "system/close_range_block.hpp"

#include <catch2/catch.hpp>

#include <sstream>

using namespace alidade;
using namespace alidade::models;

TEST_CASE("free network project: datum free read, adjusted and reported", "[system][datum]") {
  Block block = testing::close_range_block(/*self_calibration=*/true);
  block.free_network.free = true;
  std::ostringstream text;
  io::write_project(block, text);
  REQUIRE(text.str().find("datum free points=all\n") != std::string::npos);
  const Block parsed = io::parse_project_text(text.str(), "close_range.adj");
  AdjustOptions options;
  options.threads = 2;
  const AdjustmentResult free = adjust_block(parsed, options);
  REQUIRE(free.summary.converged());

  Block fixed = block;
  fixed.free_network = {};
  fixed.fixes = {{"photo.P1", {}}, {"photo.P5.X", {}}};
  const AdjustmentResult reference = adjust_block(fixed, options);
  REQUIRE(reference.summary.converged());
  // Written numbers round-trip exactly (shortest exact form), so the parsed
  // block is the same block: sigma0 agrees to the convergence level (1e-7
  // relative, free_network_test.cpp).
  CHECK(free.summary.sigma0 == Approx(reference.summary.sigma0).epsilon(1e-7));

  std::ostringstream report;
  io::write_report(free, report);
  CHECK_THAT(report.str(),
             Catch::Contains("free: inner constraints") && Catch::Contains("on all 40 points"));
  const auto json = io::result_json(free);
  CHECK(json.at("datum").at("kind") == "free");
  CHECK(io::result_json(reference).at("datum").at("kind") == "fixed");
}
