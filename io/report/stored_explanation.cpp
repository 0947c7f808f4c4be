// What `alidade explain` reads back from a result.json (see stored_explanation.hpp).
#include "alidade/io/report/stored_explanation.hpp"

#include "alidade/models/input_error.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <limits>

namespace alidade::io {
namespace {

using json = nlohmann::json;

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  const json& member(const json& object, const std::string& key, const std::string& where) const {
    if (!object.is_object() || !object.contains(key)) fail("missing key '" + where + key + "'");
    return object.at(key);
  }
  double number(const json& value, const std::string& key) const {
    if (value.is_number()) return value.get<double>();
    if (value.is_null()) return std::numeric_limits<double>::quiet_NaN();
    fail("key '" + key + "' is not a number");
  }
  std::string text(const json& value, const std::string& key) const {
    if (!value.is_string()) fail("key '" + key + "' is not a string");
    return value.get<std::string>();
  }
  std::vector<double> numbers(const json& object, const std::string& key,
                              const std::string& where) const {
    const json& list = member(object, key, where);
    if (!list.is_array()) fail("key '" + where + key + "' is not an array");
    std::vector<double> out;
    for (const json& value : list) out.push_back(number(value, where + key));
    return out;
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw models::InputError({file_, 0}, "result.json: " + message);
  }

 private:
  std::string file_;
};

json parse_file(const std::string& path, const Reader& reader) {
  std::ifstream in(path);
  if (!in) throw models::InputError({path, 0}, "cannot open result file");
  try {
    return json::parse(in);
  } catch (const json::exception& error) {
    reader.fail(std::string("not valid JSON: ") + error.what());
  }
}

void read_parameters(const json& document, const Reader& reader, StoredExplanationInput& input) {
  const json& parameters = reader.member(document, "parameters", "");
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const std::string where = "parameters[" + std::to_string(i) + "].";
    const json& p = parameters[i];
    const std::string name = reader.text(reader.member(p, "name", where), where + "name");
    StoredParameter parameter;
    parameter.given = reader.number(reader.member(p, "given", where), where + "given");
    parameter.value = reader.number(reader.member(p, "value", where), where + "value");
    parameter.sigma = reader.number(reader.member(p, "sigma", where), where + "sigma");
    parameter.state = reader.text(reader.member(p, "state", where), where + "state");
    parameter.auxiliary = reader.member(p, "auxiliary", where).get<bool>();
    input.state.values[name] = parameter.value;
    input.parameters[name] = parameter;
  }
}

void read_groups(const json& document, const Reader& reader, StoredExplanationInput& input) {
  const json& groups = reader.member(document, "groups", "");
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const std::string where = "groups[" + std::to_string(i) + "].";
    const std::string name = reader.text(reader.member(groups[i], "name", where), where + "name");
    input.state.variance_factor[name] = reader.number(
        reader.member(groups[i], "variance_factor", where), where + "variance_factor");
    if (groups[i].contains("observations_left_out")) input.groups_left_out.push_back(name);
  }
}

StoredObservation read_observation(const json& o, const Reader& reader, const std::string& where) {
  StoredObservation observation;
  const json& components = reader.member(o, "components", where);
  for (std::size_t c = 0; c < components.size(); ++c)
    observation.components.push_back(reader.text(components[c], where + "components"));
  observation.residual = reader.numbers(o, "residual", where);
  observation.sigma = reader.numbers(o, "sigma", where);
  observation.redundancy = reader.numbers(o, "redundancy", where);
  observation.w = reader.numbers(o, "w", where);
  observation.mdb = reader.numbers(o, "mdb", where);
  observation.weight = reader.number(reader.member(o, "weight", where), where + "weight");
  observation.rejected = reader.member(o, "rejected", where).get<bool>();
  return observation;
}

void read_observations(const json& document, const Reader& reader, StoredExplanationInput& input) {
  const json& observations = reader.member(document, "observations", "");
  for (std::size_t i = 0; i < observations.size(); ++i) {
    const std::string where = "observations[" + std::to_string(i) + "].";
    const json& o = observations[i];
    const models::ObservationKey key{
        reader.text(reader.member(o, "kind", where), where + "kind"),
        reader.text(reader.member(o, "photo", where), where + "photo"),
        reader.text(reader.member(o, "point", where), where + "point")};
    const StoredObservation observation = read_observation(o, reader, where);
    input.state.weight[key] = observation.weight;
    if (observation.rejected) input.state.rejected.insert(key);
    input.observations[key] = observation;
  }
}

// The groups of the carried parameters' names: camera.ID.*, mount.ID.lever
// and boresight, mount.ID.sync.
void read_calibration(const json& document, const Reader& reader, StoredExplanationInput& input) {
  if (!document.contains("calibration") || document["calibration"].is_null()) return;
  const json& stored = document["calibration"];
  CalibrationRequest request;
  request.file = reader.text(reader.member(stored, "file", "calibration."), "calibration.file");
  request.weighted = reader.member(stored, "weighted", "calibration.").get<bool>();
  request.where = {input.file + " (its calibration)", 0};
  request.camera = request.mount = request.sync = false;
  for (const json& name : reader.member(stored, "parameters", "calibration.")) {
    const std::string text = reader.text(name, "calibration.parameters");
    request.camera |= text.starts_with("camera.");
    request.sync |= text.starts_with("mount.") && text.ends_with(".sync");
    request.mount |= text.starts_with("mount.") && !text.ends_with(".sync");
  }
  input.calibration = request;
}

}  // namespace

StoredExplanationInput read_explanation_input(const std::string& path) {
  const Reader reader(path);
  const json document = parse_file(path, reader);
  StoredExplanationInput input;
  input.file = path;
  input.state.file = path;
  input.project = reader.text(reader.member(document, "project", ""), "project");
  if (!reader.member(document, "converged", "").get<bool>())
    reader.fail("the adjustment did not converge: there is nothing to explain");
  input.sigma0 = reader.number(reader.member(document, "sigma0", ""), "sigma0");
  read_parameters(document, reader, input);
  read_groups(document, reader, input);
  read_observations(document, reader, input);
  read_calibration(document, reader, input);
  input.cofactors = read_stored_result(path);
  return input;
}

}  // namespace alidade::io
