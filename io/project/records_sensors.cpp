// Parsers of camera, mount, strip and photo records.
#include "alidade/io/project/record_parsers.hpp"

#include <array>
#include <optional>

namespace alidade::io {

namespace {

std::optional<double> quantity_key(Record& record, std::string_view key, Kind kind,
                                   const Units& units) {
  const Token* token = record.key(key);
  if (!token) return std::nullopt;
  return parse_quantity(token->value, kind, units, record.position());
}

Eigen::Vector3d vector_key(Record& record, std::string_view key, Kind kind, const Units& units) {
  const Token* token = record.key(key);
  if (!token) return Eigen::Vector3d::Zero();
  const auto v = parse_uniform_vector<3>(token->value, kind, units, record.position());
  return {v[0], v[1], v[2]};
}

// A reference key=ID, or an empty view when the record does not give it.
std::string_view id_key(Record& record, std::string_view key) {
  const Token* token = record.key(key);
  if (!token) return {};
  check_id(token->value, record.position());
  return token->value;
}

void read_camera(Record& record, const Units& units, ParseState& state) {
  record.expect_fields(1, 1, "camera ID c= [x0= y0= k1= k2= k3= p1= p2=]");
  const std::string_view id = record.id(0);
  models::Camera camera;
  camera.id = std::string(id);
  camera.where = record.position().location();
  const std::optional<double> c = quantity_key(record, "c", Kind::image, units);
  if (!c) record.fail("camera: missing key c= (principal distance)", id);
  if (!(*c > 0)) record.fail("camera: expected c > 0", record.key("c")->text);
  camera.c = *c;
  camera.x0 = quantity_key(record, "x0", Kind::image, units).value_or(0.0);
  camera.y0 = quantity_key(record, "y0", Kind::image, units).value_or(0.0);
  camera.k1 = quantity_key(record, "k1", Kind::per_image_2, units).value_or(0.0);
  camera.k2 = quantity_key(record, "k2", Kind::per_image_4, units).value_or(0.0);
  camera.k3 = quantity_key(record, "k3", Kind::per_image_6, units).value_or(0.0);
  camera.p1 = quantity_key(record, "p1", Kind::per_image_1, units).value_or(0.0);
  camera.p2 = quantity_key(record, "p2", Kind::per_image_1, units).value_or(0.0);
  if (const Token* model = record.key("calibration")) {
    if (model->value == "ebner") {
      camera.calibration = models::CalibrationModel::ebner;
    } else if (model->value != "brown") {
      record.fail("expected calibration=brown or ebner", model->text);
    }
  }
  const bool ebner = camera.calibration == models::CalibrationModel::ebner;
  static constexpr std::array<std::string_view, 12> kEbnerKeys{
      "b1", "b2", "b3", "b4", "b5", "b6", "b7", "b8", "b9", "b10", "b11", "b12"};
  for (std::size_t i = 0; i < kEbnerKeys.size(); ++i) {
    if (const Token* token = record.key(kEbnerKeys[i])) {
      if (!ebner) record.fail("Ebner parameters need calibration=ebner", token->text);
      camera.ebner[i] = parse_quantity(token->value, Kind::image, units, record.position());
    }
  }
  if (const Token* base = record.key("base")) {
    if (!ebner)
      record.fail("base= is the Ebner base length; it needs calibration=ebner", base->text);
    camera.ebner_base = parse_quantity(base->value, Kind::image, units, record.position());
    if (!(camera.ebner_base > 0)) record.fail("camera: expected base > 0", base->text);
  } else if (ebner) {
    record.fail("calibration=ebner needs base= (the Ebner base length)", id);
  }
  record.finish();
  declare(state.cameras, id, state.block.cameras, "camera", record.position());
  state.block.cameras.push_back(std::move(camera));
}

void read_mount(Record& record, const Units& units, ParseState& state) {
  record.expect_fields(1, 1, "mount ID camera=ID [lever=ax,ay,az boresight=om,ph,ka sync=dt]");
  const std::string_view id = record.id(0);
  models::Mount mount;
  mount.id = std::string(id);
  mount.where = record.position().location();
  const std::string_view camera = id_key(record, "camera");
  if (camera.empty()) record.fail("mount: missing key camera=ID", id);
  mount.lever_m_camera = vector_key(record, "lever", Kind::length, units);
  mount.boresight_rad = vector_key(record, "boresight", Kind::angle, units);
  mount.sync_s = quantity_key(record, "sync", Kind::time, units).value_or(0.0);
  record.finish();
  declare(state.mounts, id, state.block.mounts, "mount", record.position());
  state.block.mounts.push_back(std::move(mount));
  state.mount_camera.push_back(camera);
}

void read_strip(Record& record, const Units& units, ParseState& state) {
  record.expect_fields(1, 1, "strip ID [t0=first|mean|TIME]");
  const std::string_view id = record.id(0);
  models::Strip strip;
  strip.id = std::string(id);
  strip.where = record.position().location();
  if (const Token* t0 = record.key("t0")) {
    if (t0->value == "first") {
      strip.t0_mode = models::StripT0::first;
    } else if (t0->value == "mean") {
      strip.t0_mode = models::StripT0::mean;
    } else {
      strip.t0_mode = models::StripT0::given;
      strip.t0_s = parse_quantity(t0->value, Kind::time, units, record.position());
    }
  }
  record.finish();
  declare(state.strips, id, state.block.strips, "strip", record.position());
  state.block.strips.push_back(std::move(strip));
}

void read_photo(Record& record, const Units& units, ParseState& state) {
  record.expect_fields(1, 1, "photo ID mount=ID [strip=ID t=TIME eo=X,Y,Z,om,ph,ka v=vx,vy,vz]");
  const std::string_view id = record.id(0);
  models::Photo photo;
  photo.id = std::string(id);
  photo.where = record.position().location();
  const std::string_view mount = id_key(record, "mount");
  const std::string_view strip = id_key(record, "strip");
  photo.t_s = quantity_key(record, "t", Kind::time, units).value_or(0.0);
  if (const Token* eo = record.key("eo")) {
    static constexpr std::array<Kind, 6> kEoKinds{Kind::length, Kind::length, Kind::length,
                                                  Kind::angle,  Kind::angle,  Kind::angle};
    std::array<std::optional<double>, 6> values;
    parse_vector(eo->value, kEoKinds, units, record.position(), false, values);
    photo.eo.emplace();
    for (std::size_t i = 0; i < 6; ++i) (*photo.eo)[i] = *values[i];
  }
  if (record.key("v")) photo.velocity_m_s = vector_key(record, "v", Kind::velocity, units);
  record.finish();
  declare(state.photos, id, state.block.photos, "photo", record.position());
  state.block.photos.push_back(std::move(photo));
  state.photo_mount.push_back(mount);
  state.photo_strip.push_back(strip);
}

}  // namespace

std::span<const RecordReader> sensor_records() {
  static constexpr RecordReader kRecords[] = {
      {"photo", [](Record& r, Units& u, ParseState& s) { read_photo(r, u, s); }},
      {"strip", [](Record& r, Units& u, ParseState& s) { read_strip(r, u, s); }},
      {"camera", [](Record& r, Units& u, ParseState& s) { read_camera(r, u, s); }},
      {"mount", [](Record& r, Units& u, ParseState& s) { read_mount(r, u, s); }},
  };
  return kRecords;
}

}  // namespace alidade::io
