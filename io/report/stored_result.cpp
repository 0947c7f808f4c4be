// result.json read back (see stored_result.hpp).
#include "alidade/io/report/stored_result.hpp"

#include "alidade/models/input_error.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <limits>

namespace alidade::io {
namespace {

using json = nlohmann::json;

[[noreturn]] void fail(const std::string& file, const std::string& message) {
  throw models::InputError({file, 0}, message);
}

const json& member(const json& object, const char* key, const std::string& file,
                   const std::string& where) {
  if (!object.is_object() || !object.contains(key))
    fail(file, "result.json: missing key '" + where + key + "'");
  return object.at(key);
}

double number(const json& value, const std::string& file, const std::string& key, bool allow_null) {
  if (value.is_number()) return value.get<double>();
  if (allow_null && value.is_null()) return std::numeric_limits<double>::quiet_NaN();
  fail(file, "result.json: key '" + key + "' is not a number");
}

std::string text(const json& value, const std::string& file, const std::string& key) {
  if (!value.is_string()) fail(file, "result.json: key '" + key + "' is not a string");
  return value.get<std::string>();
}

}  // namespace

std::optional<Eigen::Index> StoredResult::auxiliary_index(const std::string& name) const {
  for (std::size_t i = 0; i < auxiliary_names.size(); ++i)
    if (auxiliary_names[i] == name) return static_cast<Eigen::Index>(i);
  return std::nullopt;
}

std::vector<Eigen::Index> StoredResult::auxiliary_group(const std::string& name) const {
  std::vector<Eigen::Index> indices;
  for (std::size_t i = 0; i < auxiliary_names.size(); ++i) {
    const std::string& candidate = auxiliary_names[i];
    if (candidate == name ||
        (candidate.size() > name.size() && candidate.compare(0, name.size(), name) == 0 &&
         candidate[name.size()] == '.'))
      indices.push_back(static_cast<Eigen::Index>(i));
  }
  return indices;
}

std::optional<double> StoredResult::value(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return values[i];
  return std::nullopt;
}

StoredResult read_stored_result(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot open result file");
  json document;
  try {
    document = json::parse(in);
  } catch (const json::exception& error) {
    fail(path, std::string("not valid JSON: ") + error.what());
  }
  if (!document.is_object()) fail(path, "result.json: not a JSON object");

  StoredResult result;
  result.file = path;
  if (const auto project = document.find("project");
      project != document.end() && project->is_string())
    result.project = project->get<std::string>();
  result.sigma0 = number(member(document, "sigma0", path, ""), path, "sigma0", false);
  result.redundancy = number(member(document, "redundancy", path, ""), path, "redundancy", false);

  const json& parameters = member(document, "parameters", path, "");
  if (!parameters.is_array()) fail(path, "result.json: key 'parameters' is not an array");
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const std::string where = "parameters[" + std::to_string(i) + "].";
    const json& p = parameters[i];
    result.names.push_back(text(member(p, "name", path, where), path, where + "name"));
    result.values.push_back(number(member(p, "value", path, where), path, where + "value", true));
    result.sigmas.push_back(number(member(p, "sigma", path, where), path, where + "sigma", true));
  }

  const json& cofactors = member(document, "auxiliary_cofactors", path, "");
  const json& names = member(cofactors, "names", path, "auxiliary_cofactors.");
  const json& matrix = member(cofactors, "matrix", path, "auxiliary_cofactors.");
  if (!names.is_array()) fail(path, "result.json: key 'auxiliary_cofactors.names' is not an array");
  for (std::size_t i = 0; i < names.size(); ++i)
    result.auxiliary_names.push_back(
        text(names[i], path, "auxiliary_cofactors.names[" + std::to_string(i) + "]"));
  const auto n = static_cast<Eigen::Index>(names.size());
  if (!matrix.is_array() || static_cast<Eigen::Index>(matrix.size()) != n)
    fail(path, "result.json: key 'auxiliary_cofactors.matrix' is not a " + std::to_string(n) +
                   " x " + std::to_string(n) + " array");
  result.auxiliary_cofactors.resize(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const json& row = matrix[static_cast<std::size_t>(i)];
    const std::string key = "auxiliary_cofactors.matrix[" + std::to_string(i) + "]";
    if (!row.is_array() || static_cast<Eigen::Index>(row.size()) != n)
      fail(path, "result.json: key '" + key + "' does not have " + std::to_string(n) + " entries");
    for (Eigen::Index j = 0; j < n; ++j)
      result.auxiliary_cofactors(i, j) =
          number(row[static_cast<std::size_t>(j)], path, key + "[" + std::to_string(j) + "]", true);
  }
  return result;
}

}  // namespace alidade::io
