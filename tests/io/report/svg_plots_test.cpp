// Tests of io/report/svg_plots: well-formed SVG, one element per item, titles.
#include "alidade/io/report/svg_plots.hpp"
#include "text_file_search.hpp"

#include "io/report/hand_built_result.hpp"

#include <fmt/format.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace alidade;
using namespace alidade::io;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("alidade_svg_plots_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read(const fs::path& file) {
  return alidade::testing::read_text(file);
}

int count(const std::string& text, const std::string& part) {
  return alidade::testing::count_occurrences(text, part);
}

// Every tag is closed in order, and the first element is <svg>. Empty when well-formed.
std::string tag_error(const std::string& text) {
  std::vector<std::string> open;
  bool seen_root = false, root_closed = false;
  for (auto lt = text.find('<'); lt != std::string::npos; lt = text.find('<', lt + 1)) {
    const auto gt = text.find('>', lt);
    if (gt == std::string::npos) return "unterminated tag";
    const std::string tag = text.substr(lt + 1, gt - lt - 1);
    if (tag.starts_with("?")) continue;
    if (tag.find('<') != std::string::npos) return "'<' inside a tag";
    const bool closing = tag.starts_with("/"), empty = tag.ends_with("/");
    const std::string name =
        tag.substr(closing ? 1 : 0, tag.find_first_of(" /", 1) - (closing ? 1 : 0));
    if (!seen_root && (closing || name != "svg")) return "root is not <svg>";
    if (root_closed) return "element after the root";
    seen_root = true;
    if (closing) {
      if (open.empty() || open.back() != name) return "unbalanced </" + name + ">";
      open.pop_back();
      root_closed = open.empty();
    } else if (!empty) {
      open.push_back(name);
    }
  }
  if (!seen_root) return "no <svg>";
  return open.empty() ? "" : "unclosed <" + open.back() + ">";
}

// The smallest and largest y of the first sigma band's path (px).
std::pair<double, double> y_extent_of_first_band(const std::string& svg) {
  const auto band = svg.find("class=\"sigma-band\"");
  const auto element = svg.rfind("<path", band);
  const auto d = svg.find("d=\"", element) + 3;
  std::istringstream path(svg.substr(d, svg.find('"', d) - d));
  double lo = HUGE_VAL, hi = -HUGE_VAL, x = 0, y = 0;
  char command = 0, comma = 0;
  while (path >> command && command != 'Z' && path >> x >> comma >> y)
    lo = std::min(lo, y), hi = std::max(hi, y);
  return {lo, hi};
}

}  // namespace

TEST_CASE("write_plots writes four well-formed SVG files and no temporaries") {
  const auto dir = fresh_dir("files");
  write_plots(alidade::test::hand_built_result(), dir);
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    INFO(entry.path());
    CHECK(entry.path().extension() == ".svg");
    CHECK(tag_error(read(entry.path())) == "");
    ++files;
  }
  CHECK(files == 4);
}

TEST_CASE("attitude residuals: three panels with a polyline and a sigma band per strip") {
  const auto dir = fresh_dir("attitude");
  write_plots(alidade::test::hand_built_result(), dir);
  const auto svg = read(dir / "attitude_residuals.svg");
  CHECK(count(svg, "<polyline") == 3 * 2);
  CHECK(count(svg, "class=\"strip\"") == 3 * 2);
  CHECK(count(svg, "class=\"sigma-band\"") == 3 * 2);
  CHECK(count(svg, "Attitude residuals per photo along the strips") == 1);
  for (const char* label : {"roll (arcsec)", "pitch (arcsec)", "heading (arcsec)", ">s1<", ">s2<"})
    CHECK(count(svg, label) == 1);
  // Distinct colours per strip: the two strips' lines, bands and labels in two colours.
  CHECK(count(svg, "stroke=\"#1f77b4\"") == 3);
  CHECK(count(svg, "stroke=\"#d62728\"") == 3);
  CHECK(count(svg, "fill=\"#1f77b4\" fill-opacity") == 3);
}

TEST_CASE("attitude residuals: the sigma band spans +/- the a priori sigma") {
  const auto dir = fresh_dir("band");
  auto result = alidade::test::hand_built_result();
  // One strip, every residual 0: the band's top and bottom are +/- sigma
  // around the zero line, so its y extent is twice the distance of its top to zero.
  for (auto& photo : result.block.photos) photo.strip = 0;
  for (auto& o : result.observations)
    if (o.kind == models::ObservationKind::imu) o.residual.assign(3, 0.0);
  write_plots(result, dir);
  const auto svg = read(dir / "attitude_residuals.svg");
  CHECK(count(svg, "class=\"sigma-band\"") == 3);
  const auto [top, bottom] = y_extent_of_first_band(svg);
  // The panel shows +/- 1.1 times the largest of |v| and sigma (10"), here sigma,
  // on (760 - 60 - 3 * 60) / 3 px: the band covers 2 / 2.2 of it. Coordinates
  // are written to 0.1 px, so each end is within 0.05 px.
  const double panel_px = (760.0 - 60 - 3 * 60) / 3;
  CHECK(bottom - top == Approx(panel_px * 2 / 2.2).margin(0.1));
  CHECK((top + bottom) / 2 == Approx(50 + panel_px / 2).margin(0.1));  // centred on v = 0
}

TEST_CASE("GPS residuals: a plot of its own, empty when there are no GPS observations") {
  const auto dir = fresh_dir("gps");
  write_plots(alidade::test::hand_built_result(), dir);
  CHECK(count(read(dir / "gps_residuals.svg"), "no GPS observations") == 1);
}

TEST_CASE(
    "block layout: strips as lines with photo IDs at their ends, footprints, labelled points") {
  const auto dir = fresh_dir("layout");
  const auto result = alidade::test::hand_built_result();
  write_plots(result, dir);
  const auto svg = read(dir / "block_layout.svg");
  CHECK(tag_error(svg) == "");
  CHECK(count(svg, "class=\"centre\"") == 6);
  CHECK(count(svg, "class=\"ray\"") == 0);  // the ray fan is optional, off by default
  CHECK(count(svg, "class=\"strip-line\"") == 2);
  CHECK(count(svg, "class=\"footprint\"") == 6);  // each photo sees t1, t2, c1: a triangle
  // Strip s1 is stored against time order: p3 is its first photo, p1 its last.
  for (const char* id : {">p3<", ">p1<", ">p4<", ">p6<"}) CHECK(count(svg, id) == 1);
  CHECK(count(svg, ">p2<") == 0);
  CHECK(count(svg, "class=\"photo-label\"") == 4);
  CHECK(count(svg, "class=\"strip-label\"") == 2);
  CHECK(count(svg, "class=\"control\"") == 1);
  CHECK(count(svg, "class=\"check\"") == 2);
  for (const char* id : {">c1<", ">k1<", ">k2<"}) CHECK(count(svg, id) == 1);
  CHECK(count(svg, "class=\"point-label\"") == 3);
  CHECK(count(svg, "Block layout: 6 photos in 2 strips at 1 flying height, 0 of 18 tie rays") == 1);
  CHECK(count(svg, "flying height 1500 m") == 1);
  CHECK(count(svg, "E (m, frame)") == 1);
}

TEST_CASE("block layout: flying heights more than 50 m apart are told apart by the dash") {
  const auto dir = fresh_dir("heights");
  auto result = alidade::test::hand_built_result();
  for (int i = 3; i < 6; ++i) (*result.block.photos[i].eo)[2] = 3000;  // strip s2 twice as high
  write_plots(result, dir);
  const auto svg = read(dir / "block_layout.svg");
  CHECK(count(svg, "flying height 1500 m") == 1);
  CHECK(count(svg, "flying height 3000 m") == 1);
  CHECK(count(svg, "stroke-dasharray=\"\"") == 2);     // s1's line and its legend sample
  CHECK(count(svg, "stroke-dasharray=\"8,4\"") == 2);  // s2's
  CHECK(count(svg, "at 2 flying heights") == 1);
}

TEST_CASE("block layout: the ray fan on request, a line per ray") {
  const auto dir = fresh_dir("fan");
  const auto result = alidade::test::hand_built_result();
  write_plots(result, dir, {.ray_fan = true});
  const auto svg = read(dir / "block_layout.svg");
  CHECK(count(svg, "class=\"ray\"") == static_cast<int>(result.block.images.size()));
  CHECK(count(svg, "18 of 18 tie rays") == 1);
}

TEST_CASE("block layout subsamples rays beyond the limit") {
  const auto dir = fresh_dir("rays");
  auto result = alidade::test::hand_built_result();
  result.block.images.assign(45000, alidade::test::image_of(1, 0));
  write_plots(result, dir, {.ray_fan = true});
  const auto svg = read(dir / "block_layout.svg");
  const int rays = count(svg, "class=\"ray\"");
  CHECK(rays <= static_cast<int>(kMaxLayoutRays));
  CHECK(rays >= static_cast<int>(kMaxLayoutRays) / 2);
  CHECK(count(svg, fmt::format("{} of 45000 tie rays", rays)) == 1);
}

TEST_CASE("check-point differences: a vector and a height bar per intersected point") {
  const auto dir = fresh_dir("checkpoints");
  write_plots(alidade::test::hand_built_result(), dir);
  const auto svg = read(dir / "checkpoint_differences.svg");
  CHECK(count(svg, "class=\"vector\"") == 2);
  CHECK(count(svg, "class=\"bar\"") == 2);
  CHECK(count(svg, "Check points, given - intersected: RMS X 0.092 m") == 1);
  CHECK(count(svg, "dH (m)") == 1);
}

TEST_CASE("plots of an empty result say what is missing") {
  const auto dir = fresh_dir("empty");
  write_plots(models::AdjustmentResult{}, dir);
  CHECK(count(read(dir / "attitude_residuals.svg"), "no IMU observations") == 1);
  CHECK(count(read(dir / "checkpoint_differences.svg"), "no intersected check points") == 1);
  CHECK(tag_error(read(dir / "block_layout.svg")) == "");
}

TEST_CASE("block layout of a geocentric block is drawn on the tangent plane") {
  const auto dir = fresh_dir("geocentric");
  auto result = alidade::test::hand_built_result();
  result.block.frame.kind = alidade::models::FrameKind::geocentric;
  // Coordinates of ECEF size (m); the plan is the tangent plane at the centroid.
  const Eigen::Vector3d shift(4.8e6, 0.08e6, 4.16e6);
  for (auto& photo : result.block.photos)
    for (int k = 0; k < 3; ++k) (*photo.eo)[k] += shift[k];
  for (auto& point : result.block.points) {
    if (point.approx) *point.approx += shift;
    point.given += shift;
  }
  write_plots(result, dir);
  const auto svg = read(dir / "block_layout.svg");
  CHECK(tag_error(svg) == "");
  CHECK(count(svg, "class=\"centre\"") == 6);
  CHECK(count(svg, "E (m, tangent plane)") == 1);
  CHECK(count(svg, "nan") == 0);
}

TEST_CASE("write_plots throws when the folder does not exist") {
  const auto dir = fresh_dir("missing") / "not_there";
  CHECK_THROWS_AS(write_plots(alidade::test::hand_built_result(), dir), std::runtime_error);
}
