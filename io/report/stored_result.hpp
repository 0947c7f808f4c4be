// A result.json (see result_json.hpp) read back after the adjustment (by
// tests and `export`): every parameter's name, value and sigma (SI units),
// sigma0, the redundancy, the project file it names (when present) and the
// auxiliary cofactor matrix (unscaled Q, its rows and columns named by
// auxiliary_names; NaN where result.json holds null).
// Any missing or mistyped key, or an unreadable file, throws
// models::InputError naming the file and the key.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace alidade::io {

struct StoredResult {
  std::string file;
  std::string project;  // the project file the result names ("project"); empty when absent
  std::vector<std::string> names;  // parameters, in result.json order
  std::vector<double> values;
  std::vector<double> sigmas;
  double sigma0 = 0;
  double redundancy = 0;
  std::vector<std::string> auxiliary_names;
  Eigen::MatrixXd auxiliary_cofactors;

  // Index of `name` in auxiliary_names, if there.
  std::optional<Eigen::Index> auxiliary_index(const std::string& name) const;
  // Indices in auxiliary_names of `name` itself or of the components of the
  // group `name` (names starting with `name.`); empty when none.
  std::vector<Eigen::Index> auxiliary_group(const std::string& name) const;
  // Value of the parameter `name`, if there.
  std::optional<double> value(const std::string& name) const;
};

StoredResult read_stored_result(const std::string& path);

}  // namespace alidade::io
