// The estimates as CSV tables (see estimates_csv.hpp).
#include "alidade/io/report/estimates_csv.hpp"
#include "alidade/io/report/csv_line_buffer.hpp"

#include <algorithm>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace alidade::io {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// The parameter results by stem (a name without its last component,
// "point.t45." of "point.t45.X"): the range of entries of each photo's and
// point's block. The components of one block are consecutive entries
// (result assembly writes a block at a time), so a stem is looked up once
// and its components found among its few entries. The blocks are asked for
// in the order of the block's photos and points, which is mostly the order
// of the entries too: a stem is first looked for right after the entries
// found last, then (until the map exists) in one scan of the entries after
// those, and only then in a map of every stem, made on that first need.
class StemIndex {
 public:
  explicit StemIndex(const std::vector<models::ParameterResult>& parameters)
      : parameters_(parameters) {}

  // The named components of `stem`, in the order of `names`; empty when any is missing.
  std::vector<const models::ParameterResult*> components(
      std::string_view stem_of_block, std::initializer_list<std::string_view> names) {
    const std::optional<std::size_t> first = find(stem_of_block);
    if (!first) return {};
    std::vector<const models::ParameterResult*> out;
    std::size_t last = *first;
    for (const std::string_view name : names) {
      const std::optional<std::size_t> k = component(*first, stem_of_block, name);
      if (!k) return {};
      out.push_back(&parameters_[*k]);
      last = std::max(last, *k);
    }
    next_ = last + 1;
    return out;
  }

 private:
  static std::string_view stem(std::string_view name) {
    return name.substr(0, name.rfind('.') + 1);
  }
  bool has_stem(std::size_t k, std::string_view stem_of_block) const {
    return k < parameters_.size() && stem(parameters_[k].name) == stem_of_block;
  }
  // The first entry of the block, if any.
  std::optional<std::size_t> find(std::string_view stem_of_block) {
    if (has_stem(next_, stem_of_block) && (next_ == 0 || !has_stem(next_ - 1, stem_of_block)))
      return next_;
    if (first_.empty()) {
      // The first blocks asked for come after the auxiliary parameters (and
      // the points after the photos): one scan ahead, before the map.
      for (std::size_t k = next_; k < parameters_.size(); ++k)
        if (has_stem(k, stem_of_block)) return k;
    }
    if (first_.empty())
      for (std::size_t k = 0; k < parameters_.size(); ++k)
        first_.try_emplace(stem(parameters_[k].name), k);
    const auto found = first_.find(stem_of_block);
    if (found == first_.end()) return std::nullopt;
    return found->second;
  }
  std::optional<std::size_t> component(std::size_t first, std::string_view stem_of_block,
                                       std::string_view name) const {
    for (std::size_t k = first; has_stem(k, stem_of_block); ++k)
      if (std::string_view(parameters_[k].name).substr(stem_of_block.size()) == name) return k;
    return std::nullopt;
  }

  const std::vector<models::ParameterResult>& parameters_;
  std::size_t next_ = 0;  // the entry after the block found last
  std::unordered_map<std::string_view, std::size_t> first_;
};

const char* kind_name(models::PointKind kind) {
  switch (kind) {
    case models::PointKind::control:
      return "control";
    case models::PointKind::check:
      return "check";
    case models::PointKind::tie:
      break;
  }
  return "tie";
}

// ",V" with 17 significant digits (the double itself).
void append_number(CsvLineBuffer& lines, double value) {
  lines.character(',');
  lines.number(value, 17);
}

}  // namespace

void write_eo_csv(const models::AdjustmentResult& result, std::ostream& out) {
  CsvLineBuffer lines(out);
  lines.text(
      "photo,X,Y,Z,omega,phi,kappa,sigma_X,sigma_Y,sigma_Z,sigma_omega,sigma_phi,sigma_kappa\n");
  StemIndex index(result.parameters);
  std::string stem;
  for (const auto& photo : result.block.photos) {
    stem = "photo." + photo.id + ".";
    const auto p = index.components(stem, {"X", "Y", "Z", "omega", "phi", "kappa"});
    if (p.empty()) continue;
    lines.text(photo.id);
    for (int c = 0; c < 6; ++c) append_number(lines, p[c]->value * (c < 3 ? 1 : kDegPerRad));
    for (int c = 0; c < 6; ++c) append_number(lines, p[c]->sigma * (c < 3 ? 1 : kDegPerRad));
    lines.end_line();
  }
}

void write_points_csv(const models::AdjustmentResult& result, std::ostream& out) {
  CsvLineBuffer lines(out);
  lines.text("point,kind,X,Y,Z,sigma_X,sigma_Y,sigma_Z,rays\n");
  StemIndex index(result.parameters);
  const auto& block = result.block;
  std::vector<int> rays(block.points.size(), 0);
  for (const auto& image : block.images) ++rays[image.point];
  std::string stem;
  for (size_t q = 0; q < block.points.size(); ++q) {
    const auto& point = block.points[q];
    stem = "point." + point.id + ".";
    const auto p = index.components(stem, {"X", "Y", "Z"});
    if (p.empty()) continue;
    lines.text(point.id);
    lines.character(',');
    lines.text(kind_name(point.kind));
    for (const auto* component : p) append_number(lines, component->value);
    for (const auto* component : p) append_number(lines, component->sigma);
    lines.character(',');
    lines.text(std::to_string(rays[q]));
    lines.end_line();
  }
}

}  // namespace alidade::io
