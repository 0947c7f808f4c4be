// Parsers of the observation records image, gps and imu: the hot path of a
// large project (millions of `image` lines), so nothing here allocates beyond
// the block's own vectors.
#include "alidade/base/huge_pages.hpp"
#include "alidade/io/project/record_parsers.hpp"

#include <Eigen/Cholesky>

#include <array>
#include <optional>

namespace alidade::io {

namespace {

// Positive sigmas of N components from sigma=; `-` components are nullopt
// when allowed.
template <std::size_t N>
std::array<std::optional<double>, N> sigma_key(Record& record, Kind kind, const Units& units,
                                               bool allow_missing) {
  std::array<std::optional<double>, N> values;
  const Token* sigma = record.key("sigma");
  if (!sigma) return values;
  std::array<Kind, N> kinds;
  kinds.fill(kind);
  parse_vector(sigma->value, kinds, units, record.position(), allow_missing, values);
  for (const auto& value : values) {
    if (value && !(*value > 0)) {
      record.fail(std::string(record.name()) + ": expected sigma > 0", sigma->text);
    }
  }
  return values;
}

// The six comma-separated entries of cov=, in the record's squared units.
std::array<double, 6> covariance_entries(const Token& cov, double unit_si, const Record& record) {
  std::array<double, 6> entries;
  std::string_view rest = cov.value;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const std::size_t comma = rest.find(',');
    if ((comma == std::string_view::npos) != (i + 1 == entries.size())) {
      record.fail("expected cov= six comma-separated numbers xx,xy,xz,yy,yz,zz", cov.text);
    }
    entries[i] = parse_number(rest.substr(0, comma), record.position()) * unit_si * unit_si;
    rest.remove_prefix(comma == std::string_view::npos ? rest.size() : comma + 1);
  }
  return entries;
}

void read_image(Record& record, const Units& units, ParseState& state) {
  record.expect_fields(4, 4, "image PHOTO POINT x y [sigma=s|sx,sy]");
  const SourcePosition& at = record.position();
  models::ImageObservation& image = state.block.images.emplace_back();
  const std::string_view photo = record.id(0);
  const std::string_view point = record.id(1);
  image.xy_m = {parse_quantity(record.field(2), Kind::image, units, at),
                parse_quantity(record.field(3), Kind::image, units, at)};
  const auto sigma = sigma_key<2>(record, Kind::image, units, false);
  if (sigma[0]) image.sigma_m = {*sigma[0], *sigma[1]};
  record.finish();
  image.where = at.location();
  image.photo = state.photo_index(photo);
  image.point = state.points.find(point);
  if (image.photo < 0 || image.point < 0) {
    base::push_back_advised(state.forward_images, {state.block.images.size() - 1, photo, point});
  }
}

void read_gps(Record& record, const Units& units, ParseState& state) {
  record.expect_fields(4, 4, "gps PHOTO X Y Z [sigma=sx,sy,sz|cov=xx,xy,xz,yy,yz,zz]");
  const SourcePosition& at = record.position();
  models::GpsObservation gps;
  const std::string_view photo = record.id(0);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto coordinate = parse_observed_quantity(record.field(i + 1), Kind::length, units, at);
    gps.observed[i] = coordinate.has_value();
    if (coordinate) gps.position_m[static_cast<Eigen::Index>(i)] = *coordinate;
  }
  const auto sigma = sigma_key<3>(record, Kind::length, units, true);
  for (std::size_t i = 0; i < 3; ++i) {
    if (record.key("sigma") && !sigma[i]) gps.observed[i] = false;  // sigma `-`: not observed
    if (sigma[i]) gps.sigma_m[static_cast<Eigen::Index>(i)] = *sigma[i];
  }
  gps.covariance_m2 = covariance_key(record, units.length_m, gps.observed);
  if (gps.observed == std::array{false, false, false}) {
    record.fail("gps observes no coordinate", record.field(0));
  }
  record.finish();
  gps.where = at.location();
  state.block.gps.push_back(std::move(gps));
  state.gps_photo.push_back(photo);
}

void read_imu(Record& record, const Units& units, ParseState& state) {
  record.expect_fields(4, 4, "imu PHOTO roll pitch heading [sigma=sr,sp,sh|cov=rr,rp,rh,pp,ph,hh]");
  const SourcePosition& at = record.position();
  models::ImuObservation imu;
  const std::string_view photo = record.id(0);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto angle = parse_observed_quantity(record.field(i + 1), Kind::angle, units, at);
    imu.observed[i] = angle.has_value();
    if (angle) imu.rph_rad[static_cast<Eigen::Index>(i)] = *angle;
  }
  const auto sigma = sigma_key<3>(record, Kind::angle, units, true);
  for (std::size_t i = 0; i < 3; ++i) {
    if (record.key("sigma") && !sigma[i]) imu.observed[i] = false;  // sigma `-`: not observed
    if (sigma[i]) imu.sigma_rad[static_cast<Eigen::Index>(i)] = *sigma[i];
  }
  imu.covariance_rad2 = covariance_key(record, units.angle_rad, imu.observed);
  if (imu.observed == std::array{false, false, false}) {
    record.fail("imu observes no angle", record.field(0));
  }
  record.finish();
  imu.where = at.location();
  state.block.imu.push_back(std::move(imu));
  state.imu_photo.push_back(photo);
}

void reserve_images(ParseState& state, std::size_t count) {
  base::reserve_advised(state.block.images, state.block.images.size() + count);
}

}  // namespace

std::optional<Eigen::Matrix3d> covariance_key(Record& record, double unit_si,
                                              const std::array<bool, 3>& observed) {
  const Token* cov = record.key("cov");
  if (!cov) return std::nullopt;
  if (record.key("sigma")) {
    record.fail("give either sigma= or cov=, not both", cov->text);
  }
  if (observed != std::array{true, true, true}) {
    record.fail("cov= needs all three components observed (a `-` component has no covariance)",
                cov->text);
  }
  const std::array<double, 6> e = covariance_entries(*cov, unit_si, record);
  Eigen::Matrix3d covariance;
  covariance << e[0], e[1], e[2], e[1], e[3], e[4], e[2], e[4], e[5];
  if (!covariance.allFinite() || covariance.llt().info() != Eigen::Success) {
    record.fail(
        "cov= is not positive definite (entries xx,xy,xz,yy,yz,zz: is a correlation "
        "above 1 or an entry out of order?)",
        cov->text);
  }
  return covariance;
}

std::span<const RecordReader> observation_records() {
  static constexpr RecordReader kRecords[] = {
      {"image", [](Record& r, Units& u, ParseState& s) { read_image(r, u, s); }, reserve_images,
       true},
      {"gps", [](Record& r, Units& u, ParseState& s) { read_gps(r, u, s); }},
      {"imu", [](Record& r, Units& u, ParseState& s) { read_imu(r, u, s); }},
  };
  return kRecords;
}

}  // namespace alidade::io
