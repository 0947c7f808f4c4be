// The estimates as CSV tables (see estimates_csv.hpp).
#include "io/report/estimates_csv.hpp"

#include <fmt/core.h>
#include <fmt/ostream.h>

#include <numbers>
#include <string>
#include <unordered_map>
#include <vector>

namespace alidade::io {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// The parameter results by name.
std::unordered_map<std::string, const models::ParameterResult*> by_name(
    const models::AdjustmentResult& result) {
  std::unordered_map<std::string, const models::ParameterResult*> index;
  for (const auto& parameter : result.parameters) index[parameter.name] = &parameter;
  return index;
}

// The named components of `stem`, or an empty vector when any is missing.
std::vector<const models::ParameterResult*> components(
    const std::unordered_map<std::string, const models::ParameterResult*>& index,
    const std::string& stem, std::initializer_list<const char*> names) {
  std::vector<const models::ParameterResult*> out;
  for (const char* name : names) {
    const auto it = index.find(stem + name);
    if (it == index.end()) return {};
    out.push_back(it->second);
  }
  return out;
}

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

}  // namespace

void write_eo_csv(const models::AdjustmentResult& result, std::ostream& out) {
  fmt::print(out,
             "photo,X,Y,Z,omega,phi,kappa,sigma_X,sigma_Y,sigma_Z,sigma_omega,sigma_phi,"
             "sigma_kappa\n");
  const auto index = by_name(result);
  for (const auto& photo : result.block.photos) {
    const auto p =
        components(index, "photo." + photo.id + ".", {"X", "Y", "Z", "omega", "phi", "kappa"});
    if (p.empty()) continue;
    std::string line = photo.id;
    for (int c = 0; c < 6; ++c)
      line += fmt::format(",{:.17g}", p[c]->value * (c < 3 ? 1 : kDegPerRad));
    for (int c = 0; c < 6; ++c)
      line += fmt::format(",{:.17g}", p[c]->sigma * (c < 3 ? 1 : kDegPerRad));
    fmt::print(out, "{}\n", line);
  }
}

void write_points_csv(const models::AdjustmentResult& result, std::ostream& out) {
  fmt::print(out, "point,kind,X,Y,Z,sigma_X,sigma_Y,sigma_Z,rays\n");
  const auto index = by_name(result);
  const auto& block = result.block;
  std::vector<int> rays(block.points.size(), 0);
  for (const auto& image : block.images) ++rays[image.point];
  for (size_t q = 0; q < block.points.size(); ++q) {
    const auto& point = block.points[q];
    const auto p = components(index, "point." + point.id + ".", {"X", "Y", "Z"});
    if (p.empty()) continue;
    fmt::print(out, "{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{}\n", point.id,
               kind_name(point.kind), p[0]->value, p[1]->value, p[2]->value, p[0]->sigma,
               p[1]->sigma, p[2]->sigma, rays[q]);
  }
}

}  // namespace alidade::io
