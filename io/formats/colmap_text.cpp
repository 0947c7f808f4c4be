// COLMAP's text model, read and written (colmap_text.hpp).
#include "alidade/io/formats/colmap_text.hpp"

#include "alidade/io/files/atomic_file.hpp"
#include "alidade/io/files/text_file.hpp"
#include "alidade/models/input_error.hpp"

#include <fmt/core.h>
#include <fmt/ostream.h>

#include <charconv>
#include <cmath>
#include <limits>

namespace alidade::io {
namespace {

using models::InputError;
using models::SourceLocation;

// One line of a model file split at blanks, with where it stands.
struct TextLine {
  SourceLocation where;
  std::vector<std::string_view> tokens;
};

std::vector<std::string_view> split_blanks(std::string_view line) {
  std::vector<std::string_view> tokens;
  size_t at = 0;
  while (at < line.size()) {
    while (at < line.size() && (line[at] == ' ' || line[at] == '\t')) ++at;
    size_t end = at;
    while (end < line.size() && line[end] != ' ' && line[end] != '\t') ++end;
    if (end > at) tokens.push_back(line.substr(at, end - at));
    at = end;
  }
  return tokens;
}

// Every line of the file, numbered from 1, without its line end (LF or CRLF).
std::vector<TextLine> split_lines(std::string_view text, const std::string& file) {
  std::vector<TextLine> lines;
  size_t at = 0;
  for (int number = 1; at < text.size(); ++number) {
    size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(at, end - at);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back({{file, number}, split_blanks(line)});
    at = end + 1;
  }
  return lines;
}

bool is_skipped(const TextLine& line) {
  return line.tokens.empty() || line.tokens.front().front() == '#';
}

double finite_number(const TextLine& line, size_t index, std::string_view what) {
  const std::string_view token = line.tokens[index];
  double value = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc{} || end != token.data() + token.size() || !std::isfinite(value))
    throw InputError(line.where, std::string(what) + " is not a finite number", std::string(token));
  return value;
}

template <class Integer>
Integer integer(const TextLine& line, size_t index, std::string_view what) {
  const std::string_view token = line.tokens[index];
  Integer value = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc{} || end != token.data() + token.size())
    throw InputError(line.where, std::string(what) + " is not an integer in range",
                     std::string(token));
  return value;
}

void require_tokens(const TextLine& line, size_t count, std::string_view record) {
  if (line.tokens.size() < count)
    throw InputError(line.where, fmt::format("truncated {} record: {} fields, at least {} expected",
                                             record, line.tokens.size(), count));
}

ColmapCamera camera_from_line(const TextLine& line) {
  require_tokens(line, 4, "camera");
  ColmapCamera camera;
  camera.id = integer<std::uint32_t>(line, 0, "CAMERA_ID");
  camera.model = std::string(line.tokens[1]);
  camera.width = integer<std::uint64_t>(line, 2, "WIDTH");
  camera.height = integer<std::uint64_t>(line, 3, "HEIGHT");
  for (size_t i = 4; i < line.tokens.size(); ++i)
    camera.params.push_back(finite_number(line, i, "a camera parameter"));
  if (const std::string problem = colmap_camera_problem(camera); !problem.empty())
    throw InputError(line.where, "camera " + std::to_string(camera.id) + ": " + problem,
                     std::string(line.tokens[1]));
  return camera;
}

ColmapImage image_from_line(const TextLine& line) {
  require_tokens(line, 10, "image");
  if (line.tokens.size() > 10)
    throw InputError(line.where, "an image NAME must not contain blanks",
                     std::string(line.tokens[10]));
  ColmapImage image;
  image.id = integer<std::uint32_t>(line, 0, "IMAGE_ID");
  Eigen::Quaterniond& q = image.rotation_camera_from_world;
  q.w() = finite_number(line, 1, "QW");
  q.x() = finite_number(line, 2, "QX");
  q.y() = finite_number(line, 3, "QY");
  q.z() = finite_number(line, 4, "QZ");
  if (q.norm() < 0.5 || q.norm() > 2)
    throw InputError(line.where, "the quaternion QW QX QY QZ is far from unit length",
                     fmt::format("{}", q.norm()));
  q.normalize();
  for (int i = 0; i < 3; ++i) image.translation[i] = finite_number(line, 5 + i, "TX TY TZ");
  image.camera_id = integer<std::uint32_t>(line, 8, "CAMERA_ID");
  image.name = std::string(line.tokens[9]);
  return image;
}

void points2d_from_line(const TextLine& line, ColmapImage& image) {
  if (line.tokens.size() % 3 != 0)
    throw InputError(line.where,
                     fmt::format("truncated points2D record of image {}: {} fields, not a "
                                 "multiple of 3 (X Y POINT3D_ID)",
                                 image.id, line.tokens.size()));
  for (size_t i = 0; i < line.tokens.size(); i += 3) {
    ColmapPoint2D point;
    point.xy_px = {finite_number(line, i, "X"), finite_number(line, i + 1, "Y")};
    point.point3d_id = integer<std::int64_t>(line, i + 2, "POINT3D_ID");
    if (point.point3d_id < kNoPoint3D)
      throw InputError(line.where, "POINT3D_ID must be -1 or an id",
                       std::string(line.tokens[i + 2]));
    image.points2d.push_back(point);
  }
}

ColmapPoint3D point_from_line(const TextLine& line) {
  require_tokens(line, 8, "point3D");
  ColmapPoint3D point;
  point.id = integer<std::int64_t>(line, 0, "POINT3D_ID");
  for (int i = 0; i < 3; ++i) point.xyz[i] = finite_number(line, 1 + i, "X Y Z");
  for (int i = 0; i < 3; ++i) point.rgb[i] = integer<std::uint8_t>(line, 4 + i, "R G B");
  point.error_px = finite_number(line, 7, "ERROR");
  if ((line.tokens.size() - 8) % 2 != 0)
    throw InputError(line.where, fmt::format("truncated track of point3D {}: an IMAGE_ID without "
                                             "its POINT2D_IDX",
                                             point.id));
  for (size_t i = 8; i < line.tokens.size(); i += 2)
    point.track.push_back({integer<std::uint32_t>(line, i, "IMAGE_ID"),
                           integer<std::uint32_t>(line, i + 1, "POINT2D_IDX")});
  return point;
}

std::string read_model_file(const std::filesystem::path& path) {
  std::optional<std::string> text = read_text_file(path);
  if (!text)
    throw InputError({path.string(), 0},
                     "cannot read this file of the COLMAP model (missing or unreadable)");
  return std::move(*text);
}

}  // namespace

std::vector<ColmapCamera> parse_colmap_cameras_text(std::string_view text,
                                                    const std::string& file) {
  std::vector<ColmapCamera> cameras;
  for (const TextLine& line : split_lines(text, file))
    if (!is_skipped(line)) cameras.push_back(camera_from_line(line));
  return cameras;
}

std::vector<ColmapImage> parse_colmap_images_text(std::string_view text, const std::string& file) {
  const std::vector<TextLine> lines = split_lines(text, file);
  std::vector<ColmapImage> images;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (is_skipped(lines[i])) continue;
    ColmapImage image = image_from_line(lines[i]);
    if (i + 1 >= lines.size())
      throw InputError(lines[i].where,
                       "truncated image record: the points2D line after it is missing");
    points2d_from_line(lines[++i], image);
    images.push_back(std::move(image));
  }
  return images;
}

std::vector<ColmapPoint3D> parse_colmap_points_text(std::string_view text,
                                                    const std::string& file) {
  std::vector<ColmapPoint3D> points;
  for (const TextLine& line : split_lines(text, file))
    if (!is_skipped(line)) points.push_back(point_from_line(line));
  return points;
}

ColmapModel read_colmap_text_model(const std::filesystem::path& directory) {
  const auto parse = [&directory](const char* name, auto parser) {
    const std::filesystem::path path = directory / name;
    return parser(read_model_file(path), path.string());
  };
  ColmapModel model;
  model.cameras = parse("cameras.txt", parse_colmap_cameras_text);
  model.images = parse("images.txt", parse_colmap_images_text);
  model.points = parse("points3D.txt", parse_colmap_points_text);
  model.cameras_file = (directory / "cameras.txt").string();
  model.images_file = (directory / "images.txt").string();
  model.points_file = (directory / "points3D.txt").string();
  return model;
}

namespace {

void write_cameras(const std::vector<ColmapCamera>& cameras, std::ostream& out) {
  fmt::print(out,
             "# Camera list with one line of data per camera:\n"
             "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n"
             "# Number of cameras: {}\n",
             cameras.size());
  for (const ColmapCamera& camera : cameras) {
    fmt::print(out, "{} {} {} {}", camera.id, camera.model, camera.width, camera.height);
    for (double value : camera.params) fmt::print(out, " {}", value);
    fmt::print(out, "\n");
  }
}

void write_images(const std::vector<ColmapImage>& images, std::ostream& out) {
  fmt::print(out,
             "# Image list with two lines of data per image:\n"
             "#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\n"
             "#   POINTS2D[] as (X, Y, POINT3D_ID)\n"
             "# Number of images: {}\n",
             images.size());
  for (const ColmapImage& image : images) {
    const Eigen::Quaterniond& q = image.rotation_camera_from_world;
    const Eigen::Vector3d& t = image.translation;
    fmt::print(out, "{} {} {} {} {} {} {} {} {} {}\n", image.id, q.w(), q.x(), q.y(), q.z(), t.x(),
               t.y(), t.z(), image.camera_id, image.name);
    for (size_t i = 0; i < image.points2d.size(); ++i) {
      const ColmapPoint2D& point = image.points2d[i];
      fmt::print(out, "{}{} {} {}", i == 0 ? "" : " ", point.xy_px.x(), point.xy_px.y(),
                 point.point3d_id);
    }
    fmt::print(out, "\n");
  }
}

void write_points(const std::vector<ColmapPoint3D>& points, std::ostream& out) {
  fmt::print(out,
             "# 3D point list with one line of data per point:\n"
             "#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as (IMAGE_ID, POINT2D_IDX)\n"
             "# Number of points: {}\n",
             points.size());
  for (const ColmapPoint3D& point : points) {
    fmt::print(out, "{} {} {} {} {} {} {} {}", point.id, point.xyz.x(), point.xyz.y(),
               point.xyz.z(), point.rgb[0], point.rgb[1], point.rgb[2], point.error_px);
    for (const ColmapTrackElement& element : point.track)
      fmt::print(out, " {} {}", element.image_id, element.point2d_index);
    fmt::print(out, "\n");
  }
}

}  // namespace

void write_colmap_text_model(const ColmapModel& model, const std::filesystem::path& directory) {
  write_file_atomically(directory / "cameras.txt",
                        [&](std::ostream& out) { write_cameras(model.cameras, out); });
  write_file_atomically(directory / "images.txt",
                        [&](std::ostream& out) { write_images(model.images, out); });
  write_file_atomically(directory / "points3D.txt",
                        [&](std::ostream& out) { write_points(model.points, out); });
}

}  // namespace alidade::io
