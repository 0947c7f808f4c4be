// The `explain` sub-command (see explain_command.hpp).
#include "alidade/cli/explain_command.hpp"
#include "alidade/cli/run_guarded.hpp"

#include "alidade/io/project/project_parser.hpp"
#include "alidade/io/report/explanation_text.hpp"
#include "alidade/io/report/stored_explanation.hpp"
#include "alidade/models/input_error.hpp"
#include "alidade/models/observations/observation_kind.hpp"
#include "alidade/models/pipeline/adjusted_state.hpp"
#include "alidade/models/pipeline/normal_contributions.hpp"
#include "alidade/models/pipeline/observation_linearisation.hpp"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace alidade::cli {
namespace {

constexpr std::size_t kListed = 10;  // contributions and correlations shown

const models::ObservationKindInfo* kind_named(const std::string& word) {
  for (const models::ObservationKind kind : models::observation_kinds())
    if (word == models::observation_kind_name(kind)) return &models::describe(kind);
  return nullptr;
}

// `KIND IDS`: the kind, then the IDs that name one of its observations
// (ObservationKindInfo::named_by_photo, named_by_point): `image PHOTO POINT`,
// `gps PHOTO`, `imu PHOTO`, `control POINT`, `calibration`.
models::ObservationKey observation_key(const std::vector<std::string>& words) {
  const models::ObservationKindInfo& kind = *kind_named(words[0]);
  const std::size_t ids = std::size_t{kind.named_by_photo} + std::size_t{kind.named_by_point};
  if (words.size() != ids + 1)
    throw models::InputError({},
                             fmt::format("a {} observation is named by {}", words[0],
                                         ids == 2   ? "its photo and point"
                                         : ids == 0 ? "its kind alone (no ID)"
                                                    : "one ID"),
                             fmt::format("{}", fmt::join(words, " ")));
  const std::string photo = kind.named_by_photo ? words[1] : "";
  const std::string point = kind.named_by_point ? words[ids] : "";
  return {words[0], photo, point};
}

std::string key_text(const models::ObservationKey& key) {
  std::string text = key.kind;
  for (const std::string& id : {key.photo, key.point})
    if (!id.empty()) text += " " + id;
  return text;
}

int explain_observation(const io::StoredExplanationInput& input, const models::Block& block,
                        const models::ObservationKey& key) {
  const auto stored = input.observations.find(key);
  if (stored == input.observations.end() && !input.groups_left_out.empty())
    throw models::InputError(
        {input.file, 0},
        fmt::format("no such observation in result.json, which leaves out the observations of {} "
                    "(alidade adjust --no-detail): adjust without it to explain one of them",
                    fmt::join(input.groups_left_out, ", ")),
        key_text(key));
  if (stored == input.observations.end())
    throw models::InputError({input.file, 0}, "no such observation in result.json", key_text(key));
  const models::RebuiltAdjustment rebuilt = models::rebuild_adjustment(block, input.state);
  const auto id = models::find_observation(rebuilt, key);
  if (!id)
    throw models::InputError({input.project, 0}, "the project has no such observation",
                             key_text(key));
  const models::ObservationLinearisation linearisation =
      models::linearise_observation(rebuilt, *id);
  std::vector<std::vector<models::ParameterEffect>> effects;
  for (std::size_t r = 0; r < linearisation.components.size(); ++r)
    effects.push_back(models::bias_effect_on_auxiliary(block, input.state, key, static_cast<int>(r),
                                                       stored->second.mdb[r]));
  fmt::print("{}", io::observation_explanation_text(linearisation, stored->second, input, effects));
  return kSuccess;
}

int explain_parameter(const io::StoredExplanationInput& input, const models::Block& block,
                      const std::string& name) {
  const auto parameter = input.parameters.find(name);
  if (parameter == input.parameters.end())
    throw models::InputError({input.file, 0}, "no parameter of that name in result.json", name);
  const models::RebuiltAdjustment rebuilt = models::rebuild_adjustment(block, input.state);
  const models::NormalDiagonal diagonal =
      models::normal_diagonal_contributions(rebuilt, name, input.file, kListed);
  fmt::print("{}", io::parameter_explanation_text(
                       name, parameter->second, diagonal,
                       io::strongest_correlations(input.cofactors, name, kListed)));
  return kSuccess;
}

int run_explain(const std::string& file, const std::vector<std::string>& what) {
  const io::StoredExplanationInput input = io::read_explanation_input(file);
  if (!std::filesystem::exists(input.project))
    throw models::InputError({file, 0},
                             "the project this result names is not found from the current "
                             "directory (it is named as it was given to adjust: run explain "
                             "where adjust ran)",
                             input.project);
  models::Block block = io::parse_project(input.project);
  if (input.calibration) io::carry_calibration(*input.calibration, input.project, block);
  if (kind_named(what[0])) return explain_observation(input, block, observation_key(what));
  if (what.size() != 1)
    throw models::InputError({}, "expected one parameter name or KIND IDS",
                             fmt::format("{}", fmt::join(what, " ")));
  return explain_parameter(input, block, what[0]);
}

}  // namespace

void add_explain_command(CLI::App& app, Action& action) {
  auto file = std::make_shared<std::string>();
  auto what = std::make_shared<std::vector<std::string>>();
  CLI::App* command = app.add_subcommand(
      "explain",
      "one observation (image PHOTO POINT, gps PHOTO, imu PHOTO, control POINT, calibration) or "
      "one parameter of a result.json: its equation, design-matrix row and statistics");
  command->add_option("result", *file, "RESULT.json")->required();
  command->add_option("what", *what, "KIND IDS (image PHOTO POINT, gps PHOTO, ...) or PARAMETER")
      ->required();
  command->callback([&action, file, what] {
    action = [file, what] {
      return run_guarded("explain", [&] { return run_explain(*file, *what); });
    };
  });
}

}  // namespace alidade::cli
