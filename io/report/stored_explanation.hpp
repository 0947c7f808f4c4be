// What `alidade explain` reads back from a result.json (docs/results.md):
// the project it names, the adjusted state to rebuild the problem at
// (models/pipeline/adjusted_state.hpp: parameter values, group variance
// factors, robust weights and rejections), and per observation its
// statistics as written: residual, sigma, redundancy number, w-test, MDB per
// row, and its robust weight; and the calibration it carried. SI units, as in result.json. A
// missing or mistyped key throws models::InputError naming the file and the key.
#pragma once

#include "alidade/io/project/calibration_carry_over.hpp"
#include "alidade/io/report/stored_result.hpp"
#include "alidade/models/pipeline/adjusted_state.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace alidade::io {

struct StoredObservation {
  std::vector<std::string> components;
  std::vector<double> residual, sigma, redundancy, w, mdb;
  double weight = 1;
  bool rejected = false;
};

struct StoredParameter {
  double given = 0, value = 0, sigma = 0;
  std::string state;
  bool auxiliary = false;
};

struct StoredExplanationInput {
  std::string file;
  std::string project;  // as result.json names it
  double sigma0 = 0;
  models::AdjustedState state;
  std::map<models::ObservationKey, StoredObservation> observations;
  // Groups whose entries result.json left out (`observations_left_out`,
  // `alidade adjust --no-detail`): their observations in the adjustment with
  // weight 1, not rejected, and not in `observations`.
  std::vector<std::string> groups_left_out;
  std::map<std::string, StoredParameter> parameters;
  StoredResult cofactors;  // the auxiliary cofactor matrix and its names
  // The calibration the run carried over (result.json `calibration`: its
  // file, its groups as the parameter names show them, weighted or not), to
  // be carried again into the project as read: the run may have taken it
  // from `--calibration` instead of the project's record.
  std::optional<CalibrationRequest> calibration;
};

StoredExplanationInput read_explanation_input(const std::string& path);

}  // namespace alidade::io
