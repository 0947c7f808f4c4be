// Parsers of point, control and check records. The three share one
// identifier space (Block::points).
#include "alidade/base/huge_pages.hpp"
#include "alidade/io/project/record_parsers.hpp"

#include <array>
#include <optional>

namespace alidade::io {

namespace {

models::Point new_point(const Record& record, std::string_view id, models::PointKind kind) {
  models::Point point;
  point.id = std::string(id);
  point.kind = kind;
  point.where = record.position().location();
  return point;
}

// Given coordinates X Y Z at fields 1..3; `-` leaves a component unobserved.
void read_given(const Record& record, const Units& units, models::Point& point) {
  for (std::size_t i = 0; i < 3; ++i) {
    const auto value =
        parse_observed_quantity(record.field(i + 1), Kind::length, units, record.position());
    point.observed[i] = value.has_value();
    if (value) point.given[i] = *value;
  }
}

void add_point(const Record& record, std::string_view id, models::Point&& point,
               ParseState& state) {
  if (point.kind != models::PointKind::tie && point.observed == std::array{false, false, false}) {
    record.fail(std::string(record.name()) + " point observes no coordinate", id);
  }
  declare(state.points, id, state.block.points, "point", record.position());
  state.block.points.push_back(std::move(point));
}

void read_point(Record& record, const Units& units, ParseState& state) {
  if (record.field_count() != 1) record.expect_fields(4, 4, "point ID [X Y Z]");
  const std::string_view id = record.id(0);
  models::Point point = new_point(record, id, models::PointKind::tie);
  if (record.field_count() == 4) {
    Eigen::Vector3d approx;
    for (std::size_t i = 0; i < 3; ++i) {
      approx[static_cast<Eigen::Index>(i)] =
          parse_quantity(record.field(i + 1), Kind::length, units, record.position());
    }
    point.approx = approx;
  }
  record.finish();
  add_point(record, id, std::move(point), state);
}

void read_control(Record& record, const Units& units, ParseState& state) {
  record.expect_fields(4, 4, "control ID X Y Z [sigma=sx,sy,sz|cov=xx,xy,xz,yy,yz,zz]");
  const std::string_view id = record.id(0);
  models::Point point = new_point(record, id, models::PointKind::control);
  read_given(record, units, point);
  if (const Token* sigma = record.key("sigma")) {
    static constexpr std::array<Kind, 3> kKinds{Kind::length, Kind::length, Kind::length};
    std::array<std::optional<double>, 3> values;
    parse_vector(sigma->value, kKinds, units, record.position(), true, values);
    for (std::size_t i = 0; i < 3; ++i) {
      if (!values[i]) {
        point.observed[i] = false;  // sigma `-`: not observed
        continue;
      }
      if (*values[i] < 0)
        record.fail("control: expected sigma >= 0 (0 holds it fixed)", sigma->text);
      point.sigma_m[static_cast<Eigen::Index>(i)] = *values[i];
    }
  }
  point.covariance_m2 = covariance_key(record, units.length_m, point.observed);
  record.finish();
  add_point(record, id, std::move(point), state);
}

void read_check(Record& record, const Units& units, ParseState& state) {
  record.expect_fields(4, 4, "check ID X Y Z");
  const std::string_view id = record.id(0);
  models::Point point = new_point(record, id, models::PointKind::check);
  read_given(record, units, point);
  record.finish();
  add_point(record, id, std::move(point), state);
}

// Room in the block's points and in the point identifier index.
void reserve_points(ParseState& state, std::size_t count) {
  base::reserve_advised(state.block.points, state.block.points.size() + count);
  state.points.reserve(count);
}

}  // namespace

std::span<const RecordReader> point_records() {
  static constexpr RecordReader kRecords[] = {
      {"point", [](Record& r, Units& u, ParseState& s) { read_point(r, u, s); }, reserve_points,
       true},
      {"control", [](Record& r, Units& u, ParseState& s) { read_control(r, u, s); }, reserve_points,
       true},
      {"check", [](Record& r, Units& u, ParseState& s) { read_check(r, u, s); }, reserve_points,
       true},
  };
  return kRecords;
}

}  // namespace alidade::io
