// Tests of io/formats/colmap_text and colmap_binary: a small model written
// by hand in COLMAP's text format and, byte by byte, in its binary format
// (the layouts of COLMAP's documentation), read and checked value by value;
// malformed files name the file and the line or record. The readers are
// checked against COLMAP itself in tests/system/colmap_interchange_test.cpp.
#include "alidade/io/formats/colmap_binary.hpp"
#include "alidade/io/formats/colmap_text.hpp"

#include "alidade/models/input_error.hpp"

#include <catch2/catch.hpp>

#include <cstring>
#include <limits>
#include <string>

namespace {

using alidade::io::parse_colmap_cameras_binary;
using alidade::io::parse_colmap_cameras_text;
using alidade::io::parse_colmap_images_binary;
using alidade::io::parse_colmap_images_text;
using alidade::io::parse_colmap_points_binary;
using alidade::io::parse_colmap_points_text;
using alidade::models::InputError;
using Catch::Matchers::Contains;

const std::string kCameras =
    "# Camera list with one line of data per camera:\n"
    "1 SIMPLE_RADIAL 3072 2304 2559.68 1536 1152 -0.0204\n"
    "2 PINHOLE 640 480 500 501 320.5 240.5\n";

const std::string kImages =
    "# Image list with two lines of data per image:\n"
    "1 0.851773 0.0165051 0.503764 -0.142941 -0.737434 1.02973 3.74354 1 P1180141.JPG\n"
    "2362.39 248.498 58396 1784.7 268.254 59027 1784.7 268.254 -1\n"
    "2 1 0 0 0 0 0 0 2 second.jpg\n"
    "\n";

const std::string kPoints =
    "63390 1.67241 0.292931 0.609726 115 121 122 1.33927 16 6542 15 7345 6 6714 14 7227\n";

// Appends the little-endian bytes of a value.
template <class T>
void put(std::string& bytes, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  bytes.append(raw, sizeof(T));
}

std::string cameras_binary() {
  std::string b;
  put<std::uint64_t>(b, 1);
  put<std::uint32_t>(b, 7);     // CAMERA_ID
  put<std::int32_t>(b, 2);      // SIMPLE_RADIAL
  put<std::uint64_t>(b, 3072);  // WIDTH
  put<std::uint64_t>(b, 2304);  // HEIGHT
  for (double p : {2559.68, 1536.0, 1152.0, -0.0204}) put(b, p);
  return b;
}

std::string images_binary() {
  std::string b;
  put<std::uint64_t>(b, 1);
  put<std::uint32_t>(b, 3);
  for (double q : {1.0, 0.0, 0.0, 0.0, 0.5, -1.5, 2.5}) put(b, q);
  put<std::uint32_t>(b, 7);
  b += std::string("a.jpg") + '\0';
  put<std::uint64_t>(b, 2);
  put(b, 10.25);
  put(b, 20.5);
  put<std::uint64_t>(b, 99);
  put(b, 30.0);
  put(b, 40.0);
  put<std::uint64_t>(b, std::numeric_limits<std::uint64_t>::max());  // no point3D
  return b;
}

std::string points_binary() {
  std::string b;
  put<std::uint64_t>(b, 1);
  put<std::uint64_t>(b, 99);
  for (double x : {1.5, -2.5, 3.25}) put(b, x);
  for (std::uint8_t c : {std::uint8_t{10}, std::uint8_t{20}, std::uint8_t{30}}) put(b, c);
  put(b, 0.75);
  put<std::uint64_t>(b, 1);
  put<std::uint32_t>(b, 3);
  put<std::uint32_t>(b, 0);
  return b;
}

}  // namespace

TEST_CASE("colmap text: cameras, images and points read value by value", "[colmap]") {
  const auto cameras = parse_colmap_cameras_text(kCameras, "cameras.txt");
  REQUIRE(cameras.size() == 2);
  CHECK(cameras[0].model == "SIMPLE_RADIAL");
  CHECK(cameras[0].width == 3072);
  CHECK(cameras[0].params == std::vector<double>{2559.68, 1536, 1152, -0.0204});
  CHECK(cameras[1].params[1] == 501);

  const auto images = parse_colmap_images_text(kImages, "images.txt");
  REQUIRE(images.size() == 2);
  CHECK(images[0].name == "P1180141.JPG");
  CHECK(images[0].camera_id == 1);
  CHECK(images[0].translation.z() == 3.74354);
  // The quaternion is normalised: its entries were given to 6 digits.
  CHECK(images[0].rotation_camera_from_world.w() == Approx(0.851773).epsilon(1e-5));
  REQUIRE(images[0].points2d.size() == 3);
  CHECK(images[0].points2d[1].xy_px.x() == 1784.7);
  CHECK(images[0].points2d[1].point3d_id == 59027);
  CHECK(images[0].points2d[2].point3d_id == alidade::io::kNoPoint3D);
  CHECK(images[1].points2d.empty());

  const auto points = parse_colmap_points_text(kPoints, "points3D.txt");
  REQUIRE(points.size() == 1);
  CHECK(points[0].id == 63390);
  CHECK(points[0].xyz.y() == 0.292931);
  CHECK(points[0].rgb[2] == 122);
  CHECK(points[0].error_px == 1.33927);
  REQUIRE(points[0].track.size() == 4);
  CHECK(points[0].track[3].image_id == 14);
  CHECK(points[0].track[3].point2d_index == 7227);
}

TEST_CASE("colmap text: malformed records name the file and line", "[colmap]") {
  CHECK_THROWS_WITH(parse_colmap_cameras_text("1 SIMPLE_RADIAL 3072 2304 2559.68 1536\n", "c.txt"),
                    Contains("c.txt:1:") && Contains("SIMPLE_RADIAL takes 4 parameters"));
  CHECK_THROWS_WITH(
      parse_colmap_cameras_text("#\n1 FULL_OPENCV 10 10 1 1 1 1 0 0 0 0 0 0 0 0\n", "c.txt"),
      Contains("c.txt:2:") && Contains("FULL_OPENCV is not converted"));
  CHECK_THROWS_WITH(parse_colmap_cameras_text("1 PINHOLE 64\n", "c.txt"),
                    Contains("c.txt:1: truncated camera record"));
  CHECK_THROWS_WITH(parse_colmap_images_text("1 1 0 0 0 nan 0 0 1 a.jpg\n\n", "i.txt"),
                    Contains("i.txt:1: TX TY TZ is not a finite number") && Contains("'nan'"));
  CHECK_THROWS_WITH(parse_colmap_images_text("1 1 0 0 0 0 0 0 1 a.jpg\n1.5 2.5\n", "i.txt"),
                    Contains("i.txt:2: truncated points2D record of image 1"));
  CHECK_THROWS_WITH(parse_colmap_images_text("# one\n1 1 0 0 0 0 0 0 1", "i.txt"),
                    Contains("i.txt:2: truncated image record"));
  CHECK_THROWS_WITH(parse_colmap_images_text("1 1 0 0 0 0 0 0 1 my photo.jpg\n\n", "i.txt"),
                    Contains("i.txt:1: an image NAME must not contain blanks"));
  CHECK_THROWS_WITH(parse_colmap_points_text("5 1 2 3 0 0 0 0.5 1\n", "p.txt"),
                    Contains("p.txt:1: truncated track of point3D 5"));
  CHECK_THROWS_WITH(parse_colmap_points_text("\n5 1 2 inf 0 0 0 0.5\n", "p.txt"),
                    Contains("p.txt:2: X Y Z is not a finite number"));
}

TEST_CASE("colmap binary: cameras, images and points read value by value", "[colmap]") {
  const auto cameras = parse_colmap_cameras_binary(cameras_binary(), "cameras.bin");
  REQUIRE(cameras.size() == 1);
  CHECK(cameras[0].id == 7);
  CHECK(cameras[0].model == "SIMPLE_RADIAL");
  CHECK(cameras[0].height == 2304);
  CHECK(cameras[0].params == std::vector<double>{2559.68, 1536, 1152, -0.0204});

  const auto images = parse_colmap_images_binary(images_binary(), "images.bin");
  REQUIRE(images.size() == 1);
  CHECK(images[0].name == "a.jpg");
  CHECK(images[0].translation == Eigen::Vector3d(0.5, -1.5, 2.5));
  REQUIRE(images[0].points2d.size() == 2);
  CHECK(images[0].points2d[0].xy_px == Eigen::Vector2d(10.25, 20.5));
  CHECK(images[0].points2d[0].point3d_id == 99);
  CHECK(images[0].points2d[1].point3d_id == alidade::io::kNoPoint3D);

  const auto points = parse_colmap_points_binary(points_binary(), "points3D.bin");
  REQUIRE(points.size() == 1);
  CHECK(points[0].xyz == Eigen::Vector3d(1.5, -2.5, 3.25));
  CHECK(points[0].rgb[1] == 20);
  CHECK(points[0].error_px == 0.75);
  REQUIRE(points[0].track.size() == 1);
  CHECK(points[0].track[0].image_id == 3);
}

TEST_CASE("colmap binary: malformed files name the file, the record and the byte", "[colmap]") {
  std::string truncated = images_binary();
  truncated.resize(truncated.size() - 3);
  CHECK_THROWS_WITH(
      parse_colmap_images_binary(truncated, "images.bin"),
      Contains("images.bin: truncated image record 0 (id 3)") && Contains("points2D do not fit"));
  std::string unknown = cameras_binary();
  unknown[12] = 6;  // MODEL_ID 6: FULL_OPENCV
  CHECK_THROWS_WITH(parse_colmap_cameras_binary(unknown, "cameras.bin"),
                    Contains("camera record 0 (id 7)") && Contains("FULL_OPENCV is not converted"));
  std::string not_finite = points_binary();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::memcpy(not_finite.data() + 16, &nan, sizeof nan);  // X of point 0
  CHECK_THROWS_WITH(parse_colmap_points_binary(not_finite, "points3D.bin"),
                    Contains("point3D record 0 (id 99): X Y Z is not finite"));
  CHECK_THROWS_WITH(parse_colmap_points_binary(points_binary() + "x", "points3D.bin"),
                    Contains("1 bytes after the last record"));
  CHECK_THROWS_WITH(alidade::io::read_colmap_model("/nonexistent/sparse"),
                    Contains("/nonexistent/sparse") && Contains("not a directory"));
}
