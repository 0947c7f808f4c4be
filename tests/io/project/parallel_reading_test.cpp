// Tests of reading a project on several threads (io/project/record_runs.hpp):
// a project with two long runs of image, point, control and check records
// (comments, blank lines and forward references inside, a `units` record
// between them) reads into the same block, bit for bit, on 1, 2 and 3
// threads, and builds the same lsq::Problem; errors placed deep in the first
// or the second chunk of a run are reported with the same message and the
// exact file:line as on one thread, the first error in file order winning.
// One thread is the reference: it reads line by line, the code path the rest
// of the parser tests pin down.
#include "alidade/io/project/line_survey.hpp"
#include "alidade/io/project/project_parser.hpp"
#include "alidade/io/project/record_runs.hpp"
#include "alidade/models/input_error.hpp"
#include "alidade/models/problem_builder.hpp"

#include <fmt/format.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

using alidade::io::parse_project_text;
using alidade::models::Block;
using alidade::models::InputError;

namespace {

constexpr int kPhotos = 50;
constexpr int kPointsPerRun = 6000;  // each with 3 image records: 24000 lines per run
constexpr int kPhotoStep = 7;        // photos of point k: (k + j * 7) mod 50, j = 0..2, distinct

// The project as lines, with the 0-based index of every point declaration.
struct Project {
  std::vector<std::string> lines;
  std::vector<std::size_t> point_line;  // per point
  std::size_t run_a_begin = 0, run_a_end = 0;

  std::string text() const {
    std::string all;
    for (const std::string& line : lines) all += line + "\n";
    return all;
  }
};

std::string image_line(int point, int j, double scale) {
  const int photo = 1001 + (point + j * kPhotoStep) % kPhotos;
  const double x = scale * (0.001 * point + 0.37 * j - 41.0);
  const double y = scale * (-0.002 * point + 0.11 * j + 17.5);
  std::string line = "image " + std::to_string(photo) + " p" + std::to_string(point) + " " +
                     std::to_string(x) + " " + std::to_string(y);
  if ((point + j) % 4 == 0) line += " sigma=" + std::to_string(0.003 * scale);
  return line;
}

std::string point_line(int point) {
  const std::string xyz =
      fmt::format(" {} {} {}", std::to_string(10.0 * (point % 97)),
                  std::to_string(7.5 * (point % 89)), std::to_string(100.0 + point % 13));
  const std::string id = std::to_string(point);
  if (point % 500 == 3) return "control p" + id + xyz + " sigma=0.02,0.02,0.03";
  if (point % 500 == 7) return "check p" + id + xyz;
  return "point p" + id + xyz;
}

Project make_project() {
  Project p;
  p.point_line.resize(2 * kPointsPerRun);
  auto& lines = p.lines;
  lines = {"camera rmk c=153.0", "mount m1 camera=rmk", "sigma image=3um gps=0.05 imu=0.005"};
  for (int k = 0; k < kPhotos; ++k) {
    lines.push_back("photo " + std::to_string(1001 + k) + " mount=m1 t=" + std::to_string(k) +
                    " eo=" + std::to_string(30.0 * k) + ",0,1000,0,0,0");
  }
  // Run A: each point followed by its images, comments and blanks between.
  p.run_a_begin = lines.size();
  for (int k = 0; k < kPointsPerRun; ++k) {
    if (k % 1000 == 500) lines.push_back("  # a comment inside the run");
    if (k % 1000 == 700) lines.push_back("");
    p.point_line[k] = lines.size();
    lines.push_back(point_line(k));
    for (int j = 0; j < 3; ++j) lines.push_back(image_line(k, j, 1.0));
  }
  p.run_a_end = lines.size();
  lines.push_back("units image=um");
  // Run B: images in um naming points declared after them, then the points.
  for (int k = kPointsPerRun; k < 2 * kPointsPerRun; ++k)
    for (int j = 0; j < 3; ++j) lines.push_back(image_line(k, j, 1000.0));
  for (int k = kPointsPerRun; k < 2 * kPointsPerRun; ++k) {
    p.point_line[k] = lines.size();
    lines.push_back(point_line(k));
  }
  for (int k = 0; k < kPhotos; ++k)
    lines.push_back("gps " + std::to_string(1001 + k) + " " + std::to_string(30.0 * k) +
                    " 0 1001.5");
  return p;
}

Block read(const std::string& text, int threads) {
  return parse_project_text(text, "big.adj", {}, threads);
}

std::string error_of(const std::string& text, int threads) {
  try {
    read(text, threads);
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Eigen vectors, matrices and maps of them, compared as stored.
template <class A, class B>
bool same_bits(const A& a, const B& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), static_cast<std::size_t>(a.size()) * sizeof(double)) == 0;
}

void check_same_block(const Block& a, const Block& b) {
  REQUIRE(a.images.size() == b.images.size());
  for (std::size_t i = 0; i < a.images.size(); ++i) {
    const auto &x = a.images[i], &y = b.images[i];
    INFO("image " << i);
    REQUIRE(x.photo == y.photo);
    REQUIRE(x.point == y.point);
    REQUIRE(same_bits(x.xy_m, y.xy_m));
    REQUIRE(same_bits(x.sigma_m, y.sigma_m));
    REQUIRE(x.where.file == y.where.file);
    REQUIRE(x.where.line == y.where.line);
  }
  REQUIRE(a.points.size() == b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    const auto &x = a.points[i], &y = b.points[i];
    INFO("point " << i);
    REQUIRE(x.id == y.id);
    REQUIRE(x.kind == y.kind);
    REQUIRE(x.approx.has_value() == y.approx.has_value());
    if (x.approx) REQUIRE(same_bits(*x.approx, *y.approx));
    REQUIRE(same_bits(x.given, y.given));
    REQUIRE(x.observed == y.observed);
    REQUIRE(same_bits(x.sigma_m, y.sigma_m));
    REQUIRE(x.where.line == y.where.line);
  }
  REQUIRE(a.photos.size() == b.photos.size());
  REQUIRE(a.gps.size() == b.gps.size());
  for (std::size_t i = 0; i < a.gps.size(); ++i) REQUIRE(a.gps[i].photo == b.gps[i].photo);
}

void check_same_problem(const alidade::lsq::Problem& a, const alidade::lsq::Problem& b) {
  REQUIRE(a.block_count() == b.block_count());
  for (int k = 0; k < a.block_count(); ++k) REQUIRE(a.block_name(k) == b.block_name(k));
  REQUIRE(same_bits(a.all_values(), b.all_values()));
  REQUIRE(a.observation_count() == b.observation_count());
  for (std::int64_t i = 0; i < a.observation_count(); ++i) {
    INFO("observation " << i);
    REQUIRE(a.observation(i).model == b.observation(i).model);
    REQUIRE(a.observation(i).group == b.observation(i).group);
    const auto blocks_a = a.observation_blocks(i), blocks_b = b.observation_blocks(i);
    REQUIRE(std::equal(blocks_a.begin(), blocks_a.end(), blocks_b.begin(), blocks_b.end()));
    const auto data_a = a.observation_data(i), data_b = b.observation_data(i);
    for (std::size_t d = 0; d < data_a.size(); ++d) REQUIRE(same_bits(data_a[d], data_b[d]));
    REQUIRE(same_bits(a.covariance(i), b.covariance(i)));
    REQUIRE(same_bits(a.whitening(i), b.whitening(i)));
  }
}

// The 1-based line number of index `i` in the message form "big.adj:LINE:".
std::string at_line(std::size_t i) {
  return "big.adj:" + std::to_string(i + 1) + ":";
}

}  // namespace

TEST_CASE("parallel reading: the same block and problem on 1, 2 and 3 threads") {
  const Project project = make_project();
  // Both runs must be long enough to be read in chunks, else this tests nothing.
  REQUIRE(project.run_a_end - project.run_a_begin >= alidade::io::kMinParallelRunLines);
  const std::string text = project.text();
  const Block one = read(text, 1);
  REQUIRE(one.images.size() == 6 * kPointsPerRun);
  REQUIRE(one.points.size() == 2 * kPointsPerRun);
  // Run B's image coordinates are written in um: the units record between the runs holds.
  CHECK(one.images.back().xy_m.x() == Approx(1e-3 * 1e-3 * 1000.0 * (0.001 * 11999 + 0.74 - 41.0)));
  const auto built_one = alidade::models::build_problem(one);
  for (const int threads : {2, 3}) {
    INFO(threads << " threads");
    const Block many = read(text, threads);
    check_same_block(one, many);
    check_same_problem(built_one.problem, alidade::models::build_problem(many).problem);
  }
}

TEST_CASE("parallel reading: the line survey in pieces is the survey in one") {
  using namespace alidade::io;
  const std::string text = make_project().text();
  static constexpr RecordReader kReaders[] = {{"image", nullptr, nullptr, true},
                                              {"point", nullptr, nullptr, true},
                                              {"control", nullptr, nullptr, true},
                                              {"check", nullptr, nullptr, true}};
  const std::vector<Reservation> none;
  const std::vector<std::string_view> independent = independent_names(kReaders);
  const LineSurvey one = survey_lines(text, none, independent, kMinParallelRunLines, 1);
  REQUIRE(one.runs.size() == 2);  // run A and run B, the units record between them
  for (const int threads : {2, 3, 4}) {
    INFO(threads << " threads");
    const LineSurvey many = survey_lines(text, none, independent, kMinParallelRunLines, threads);
    REQUIRE(many.runs.size() == one.runs.size());
    for (std::size_t r = 0; r < one.runs.size(); ++r) {
      CHECK(many.runs[r].begin == one.runs[r].begin);
      CHECK(many.runs[r].end == one.runs[r].end);
      CHECK(many.runs[r].first_line == one.runs[r].first_line);
      CHECK(many.runs[r].line_count == one.runs[r].line_count);
      // Every mark is the start of a line, with that line's number (counted here).
      for (const LineRun::Mark& mark : many.runs[r].marks) {
        REQUIRE(text[mark.offset - 1] == '\n');
        CHECK(mark.line == 1 + std::count(text.begin(), text.begin() + mark.offset, '\n'));
      }
    }
  }
}

TEST_CASE("parallel reading: an error deep in a chunk names the exact file:line") {
  const Project project = make_project();
  // An image line about 5000 lines into run A, and one 2000 lines before its end.
  const auto image_from = [&](std::size_t index) {
    while (!project.lines[index].starts_with("image")) ++index;
    return index;
  };
  const std::size_t first_chunk = image_from(project.run_a_begin + 5000);
  const std::size_t second_chunk = image_from(project.run_a_end - 2000);
  const auto with = [&](std::vector<std::pair<std::size_t, std::string>> changes) {
    Project changed = project;
    for (auto& [index, line] : changes) changed.lines[index] = line;
    return changed.text();
  };
  const auto expect = [&](const std::string& text, const std::string& where,
                          const std::string& message) {
    const std::string one = error_of(text, 1);
    CHECK(one.starts_with(where));
    CHECK(one.find(message) != std::string::npos);
    for (const int threads : {2, 3}) CHECK(error_of(text, threads) == one);
  };
  SECTION("a bad number in the second chunk") {
    expect(with({{second_chunk, "image 1001 p5 1.0x 2.0"}}), at_line(second_chunk),
           "unknown unit 'x'");
  }
  SECTION("the first chunk's error wins over the second's") {
    expect(with({{first_chunk, "image 1001 p5 1.0 two"}, {second_chunk, "image 1001 p5 1.0x 2"}}),
           at_line(first_chunk), "expected a number");
  }
  SECTION("a duplicate of a first-chunk point, before a later error in its own chunk") {
    const std::size_t first = project.point_line[100];
    const std::size_t duplicate = project.point_line[kPointsPerRun - 600];
    expect(with({{duplicate, "point p100 1 2 3"}, {second_chunk, "image 1001 p5 1.0x 2"}}),
           at_line(duplicate),
           "duplicate point ID, first declared at big.adj:" + std::to_string(first + 1));
  }
  SECTION("a duplicate within the second chunk") {
    const std::size_t first = project.point_line[kPointsPerRun - 700];
    const std::size_t duplicate = project.point_line[kPointsPerRun - 650];
    expect(with({{duplicate, "point p" + std::to_string(kPointsPerRun - 700)}}), at_line(duplicate),
           "duplicate point ID, first declared at big.adj:" + std::to_string(first + 1));
  }
  SECTION("an undeclared point, found when references are resolved") {
    expect(with({{second_chunk, "image 1001 nowhere 1.0 2.0"}}), at_line(second_chunk),
           "undeclared point");
  }
  SECTION("a control character deep in the second chunk") {
    expect(with({{second_chunk, "image 1001 p5 1.0 2.0 \x01"}}), at_line(second_chunk),
           "control character");
  }
}
