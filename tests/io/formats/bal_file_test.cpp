// Tests of io/formats/bal_file: the reader on a tiny hand-written BAL text, errors
// naming FILE:LINE, the problem built from it, and (when the shared data are
// present) the three BAL files, plain and bzip2, against the Ceres
// reference's initial cost.
#include "alidade/io/formats/bal_file.hpp"

#include "alidade/lsq/solver.hpp"
#include "alidade/models/input_error.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

using alidade::io::make_bal_problem;
using alidade::io::parse_bal;
using alidade::io::read_bal_file;
using alidade::models::InputError;
using Catch::Matchers::Contains;

const std::filesystem::path kBalDir = std::filesystem::path(ALIDADE_SHARED_DATA_DIR) / "bal";

// Two cameras at z = +10 and +20 looking down -z (w = 0, t = (0, 0, -10)
// and (0, 0, -20)), f = 100 and 200, no distortion; two points. Point 0 at
// (1, 2, 0): P = (1, 2, -10) and (1, 2, -20), p = (0.1, 0.2) and
// (0.05, 0.1), pixel (10, 20) in both. Point 1 at (-2, 0, 0): pixel (-20, 0)
// in both. The observations differ from these by (+1, 0), (0, -1), (0, 0)
// and (0.5, 0.5), so v^T P v = 1 + 1 + 0 + 0.5 = 2.5. Line numbers matter.
const std::string kTiny =
    "2 2 4\n"          // 1
    "0 0 11 20\n"      // 2
    "1 0 10 19\n"      // 3
    "0 1 -20 0\n"      // 4
    "1 1 -19.5 0.5\n"  // 5
    "0\n0\n0\n"        // 6-8   camera 0: w
    "0\n0\n-10\n"      // 9-11  t
    "100\n0\n0\n"      // 12-14 f, k1, k2
    "0 0 0 0 0 -20\n"  // 15    camera 1: w, t
    "200 0 0\n"        // 16    f, k1, k2
    "1 2 0\n"          // 17    point 0
    "-2 0 0\n";        // 18    point 1

std::string replace_line(const std::string& text, int line, const std::string& with) {
  size_t begin = 0;
  for (int k = 1; k < line; ++k) begin = text.find('\n', begin) + 1;
  const size_t end = text.find('\n', begin);
  return text.substr(0, begin) + with + text.substr(end);
}

}  // namespace

TEST_CASE("bal file: a tiny problem is read as written") {
  const auto bal = parse_bal(kTiny, "tiny.txt");
  CHECK(bal.camera_count == 2);
  CHECK(bal.point_count == 2);
  REQUIRE(bal.observations.size() == 4);
  CHECK(bal.observations[3].camera == 1);
  CHECK(bal.observations[3].point == 1);
  CHECK(bal.observations[3].x == -19.5);
  CHECK(bal.observations[3].y == 0.5);
  REQUIRE(bal.cameras.size() == 18);
  CHECK(bal.cameras[5] == -10);
  CHECK(bal.cameras[6] == 100);
  CHECK(bal.cameras[14] == -20);
  REQUIRE(bal.points.size() == 6);
  CHECK(bal.points[3] == -2);
}

TEST_CASE("bal file: the problem has reduced cameras, eliminated points, sigma 1 pixel, a datum") {
  const auto problem = make_bal_problem(parse_bal(kTiny, "tiny.txt"));
  REQUIRE(problem.block_count() == 4);
  CHECK(problem.block_name(0) == "camera.0");
  CHECK(problem.block_size(0) == 9);
  CHECK_FALSE(problem.is_eliminated(1));
  CHECK(problem.block_name(3) == "point.1");
  CHECK(problem.is_eliminated(3));
  CHECK(problem.component_name(1, 6) == "camera.1.f");
  CHECK(problem.observation_count() == 4);
  // Datum: camera 0's w and t, and camera 1's t_z (its centre lies 10 along
  // z from camera 0's) are held: 24 - 7 unknowns.
  CHECK(problem.unknown_count() == 17);
  for (int c = 0; c < 6; ++c) CHECK(problem.state(0, c) == alidade::lsq::ComponentState::fixed);
  CHECK(problem.state(0, 6) == alidade::lsq::ComponentState::free);
  CHECK(problem.state(1, 5) == alidade::lsq::ComponentState::fixed);
  CHECK(problem.state(1, 3) == alidade::lsq::ComponentState::free);
  CHECK(alidade::lsq::weighted_square_sum(problem) == Approx(2.5).epsilon(1e-14));
}

TEST_CASE("bal file: errors name the file and line") {
  const auto error_of = [](const std::string& text) {
    try {
      parse_bal(text, "bad.txt");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error_of(replace_line(kTiny, 3, "2 0 10 19")),
             Contains("bad.txt:3: camera index out of range [0, 2) (got '2')"));
  CHECK_THAT(error_of(replace_line(kTiny, 4, "0 -1 -20 0")),
             Contains("bad.txt:4: point index out of range"));
  CHECK_THAT(error_of(replace_line(kTiny, 5, "1 1 -19.5 0.5x")),
             Contains("bad.txt:5: expected a finite number for observed y (got '0.5x')"));
  CHECK_THAT(error_of(replace_line(kTiny, 12, "nan")),
             Contains("bad.txt:12: expected a finite number for camera parameter"));
  CHECK_THAT(error_of(replace_line(kTiny, 1, "2 2")),
             Contains("bad.txt:2: number of observations"));
  CHECK_THAT(error_of(replace_line(kTiny, 1, "0 2 4")),
             Contains("bad.txt:1: number of cameras out of range"));
  CHECK_THAT(error_of(replace_line(kTiny, 18, "-2 0")), Contains("bad.txt:18: missing point"));
  CHECK_THAT(error_of(kTiny + "7\n"),
             Contains("bad.txt:19: unexpected text after the last point (got '7')"));
}

TEST_CASE("bal file: a plain file is read, a missing one is an input error") {
  const auto path = std::filesystem::temp_directory_path() / "alidade_bal_file_test.txt";
  std::ofstream(path) << kTiny;
  CHECK(read_bal_file(path).observations.size() == 4);
  std::filesystem::remove(path);
  CHECK_THROWS_AS(read_bal_file(path), InputError);
}

TEST_CASE("bal file: the shared BAL problems, against the Ceres reference") {
  if (!std::filesystem::exists(kBalDir)) {
    WARN("skipped: " << kBalDir << " is absent");
    return;
  }
  struct Expected {
    const char* name;
    int cameras, points, observations;
  };
  for (const Expected e : {Expected{"problem-16-22106-pre.txt.bz2", 16, 22106, 83718},
                           Expected{"problem-21-11315-pre.txt.bz2", 21, 11315, 36455},
                           Expected{"problem-49-7776-pre.txt.bz2", 49, 7776, 31843}}) {
    INFO(e.name);
    const auto bal = read_bal_file(kBalDir / e.name);
    CHECK(bal.camera_count == e.cameras);
    CHECK(bal.point_count == e.points);
    CHECK(bal.observations.size() == size_t(e.observations));
    if (std::string(e.name).starts_with("problem-16")) {
      // Ceres' solving FAQ: initial cost 4.185660e+06 = v^T P v / 2.
      const auto problem = make_bal_problem(bal);
      CHECK(alidade::lsq::weighted_square_sum(problem) / 2 == Approx(4.185660e6).epsilon(2e-7));
    }
  }
}
