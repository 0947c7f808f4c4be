// COLMAP's binary model, read (colmap_binary.hpp).
#include "alidade/io/formats/colmap_binary.hpp"

#include "alidade/io/files/text_file.hpp"
#include "alidade/io/formats/colmap_text.hpp"
#include "alidade/models/input_error.hpp"

#include <fmt/core.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

namespace alidade::io {
namespace {

using models::InputError;

static_assert(std::endian::native == std::endian::little,
              "COLMAP's binary files are little-endian; this reader assumes a little-endian host");

// Reads little-endian values from the bytes of one file, naming the file,
// the record being read and the byte offset when the bytes run out.
class ByteReader {
 public:
  ByteReader(std::string_view bytes, const std::string& file) : bytes_(bytes), file_(file) {}

  void start_record(std::string_view kind, std::uint64_t index) {
    record_ = fmt::format("{} record {}", kind, index);
  }
  void name_record(std::uint64_t id) { record_ += fmt::format(" (id {})", id); }

  template <class T>
  T value(std::string_view what) {
    if (bytes_.size() - at_ < sizeof(T))
      fail(fmt::format("truncated {}: the file ends in its {}", record_, what));
    T out;
    std::memcpy(&out, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return out;
  }
  double finite(std::string_view what) {
    const double out = value<double>(what);
    if (!std::isfinite(out)) fail_record(fmt::format("{} is not finite ({})", what, out));
    return out;
  }
  std::string text(std::string_view what) {
    const size_t end = bytes_.find('\0', at_);
    if (end == std::string_view::npos)
      fail(fmt::format("truncated {}: the file ends in its {}", record_, what));
    std::string out(bytes_.substr(at_, end - at_));
    at_ = end + 1;
    return out;
  }
  // A count of entries of `entry_bytes` each, checked against the bytes left.
  std::uint64_t count(std::string_view what, std::uint64_t entry_bytes) {
    const auto n = value<std::uint64_t>(what);
    if (n > (bytes_.size() - at_) / entry_bytes)
      fail(fmt::format("truncated {}: {} {} do not fit in the {} bytes left", record_, n, what,
                       bytes_.size() - at_));
    return n;
  }
  void finish() {
    if (at_ != bytes_.size())
      throw InputError({file_, 0}, fmt::format("{} bytes after the last record, at byte {}",
                                               bytes_.size() - at_, at_));
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw InputError({file_, 0}, fmt::format("{}, at byte {}", message, at_));
  }
  // A value of the current record is wrong: the message names the record.
  [[noreturn]] void fail_record(const std::string& message) const {
    fail(record_ + ": " + message);
  }

 private:
  std::string_view bytes_;
  const std::string& file_;
  size_t at_ = 0;
  std::string record_ = "header";
};

ColmapCamera camera_record(ByteReader& in) {
  ColmapCamera camera;
  camera.id = in.value<std::uint32_t>("CAMERA_ID");
  in.name_record(camera.id);
  const auto model_id = in.value<std::int32_t>("MODEL_ID");
  camera.model = colmap_model_name(model_id);
  if (camera.model.empty()) in.fail_record(fmt::format("unknown MODEL_ID {}", model_id));
  camera.width = in.value<std::uint64_t>("WIDTH");
  camera.height = in.value<std::uint64_t>("HEIGHT");
  if (colmap_parameter_count(camera.model) == 0) in.fail_record(colmap_camera_problem(camera));
  for (int i = 0; i < colmap_parameter_count(camera.model); ++i)
    camera.params.push_back(in.finite("PARAMS"));
  if (const std::string problem = colmap_camera_problem(camera); !problem.empty())
    in.fail_record(problem);
  return camera;
}

ColmapImage image_record(ByteReader& in) {
  ColmapImage image;
  image.id = in.value<std::uint32_t>("IMAGE_ID");
  in.name_record(image.id);
  Eigen::Quaterniond& q = image.rotation_camera_from_world;
  q.w() = in.finite("QW");
  q.x() = in.finite("QX");
  q.y() = in.finite("QY");
  q.z() = in.finite("QZ");
  if (q.norm() < 0.5 || q.norm() > 2)
    in.fail_record(fmt::format("the quaternion is far from unit length ({})", q.norm()));
  q.normalize();
  for (int i = 0; i < 3; ++i) image.translation[i] = in.finite("TX TY TZ");
  image.camera_id = in.value<std::uint32_t>("CAMERA_ID");
  image.name = in.text("NAME");
  const std::uint64_t n = in.count("points2D", 24);
  image.points2d.resize(n);
  for (ColmapPoint2D& point : image.points2d) {
    point.xy_px.x() = in.finite("points2D X");
    point.xy_px.y() = in.finite("points2D Y");
    const auto id = in.value<std::uint64_t>("POINT3D_ID");
    point.point3d_id = id == std::numeric_limits<std::uint64_t>::max()
                           ? kNoPoint3D
                           : static_cast<std::int64_t>(id);
  }
  return image;
}

ColmapPoint3D point_record(ByteReader& in) {
  ColmapPoint3D point;
  point.id = static_cast<std::int64_t>(in.value<std::uint64_t>("POINT3D_ID"));
  in.name_record(static_cast<std::uint64_t>(point.id));
  for (int i = 0; i < 3; ++i) point.xyz[i] = in.finite("X Y Z");
  for (int i = 0; i < 3; ++i) point.rgb[i] = in.value<std::uint8_t>("R G B");
  point.error_px = in.finite("ERROR");
  point.track.resize(in.count("track elements", 8));
  for (ColmapTrackElement& element : point.track) {
    element.image_id = in.value<std::uint32_t>("track IMAGE_ID");
    element.point2d_index = in.value<std::uint32_t>("track POINT2D_IDX");
  }
  return point;
}

template <class Record>
std::vector<Record> records(std::string_view bytes, const std::string& file, std::string_view kind,
                            std::uint64_t least_bytes, Record (*read)(ByteReader&)) {
  ByteReader in(bytes, file);
  const std::uint64_t count = in.count(std::string(kind) + " records", least_bytes);
  std::vector<Record> out;
  out.reserve(count);
  for (std::uint64_t i = 0; i < count; ++i) {
    in.start_record(kind, i);
    out.push_back(read(in));
  }
  in.finish();
  return out;
}

std::string read_model_file(const std::filesystem::path& path) {
  std::optional<std::string> bytes = read_text_file(path);
  if (!bytes)
    throw InputError({path.string(), 0},
                     "cannot read this file of the COLMAP model (missing or unreadable)");
  return std::move(*bytes);
}

}  // namespace

std::vector<ColmapCamera> parse_colmap_cameras_binary(std::string_view bytes,
                                                      const std::string& file) {
  return records<ColmapCamera>(bytes, file, "camera", 24, camera_record);
}

std::vector<ColmapImage> parse_colmap_images_binary(std::string_view bytes,
                                                    const std::string& file) {
  return records<ColmapImage>(bytes, file, "image", 73, image_record);
}

std::vector<ColmapPoint3D> parse_colmap_points_binary(std::string_view bytes,
                                                      const std::string& file) {
  return records<ColmapPoint3D>(bytes, file, "point3D", 51, point_record);
}

ColmapModel read_colmap_binary_model(const std::filesystem::path& directory) {
  const auto parse = [&directory](const char* name, auto parser) {
    const std::filesystem::path path = directory / name;
    return parser(read_model_file(path), path.string());
  };
  ColmapModel model;
  model.cameras = parse("cameras.bin", parse_colmap_cameras_binary);
  model.images = parse("images.bin", parse_colmap_images_binary);
  model.points = parse("points3D.bin", parse_colmap_points_binary);
  model.cameras_file = (directory / "cameras.bin").string();
  model.images_file = (directory / "images.bin").string();
  model.points_file = (directory / "points3D.bin").string();
  return model;
}

ColmapModel read_colmap_model(const std::filesystem::path& directory) {
  if (!std::filesystem::is_directory(directory))
    throw InputError({directory.string(), 0}, "not a directory holding a COLMAP sparse model");
  if (std::filesystem::exists(directory / "cameras.bin"))
    return read_colmap_binary_model(directory);
  return read_colmap_text_model(directory);
}

}  // namespace alidade::io
