// Reader for the NIST StRD nonlinear-regression files (*.dat).
//
// A file gives the problem's name ("Dataset Name:"), its level of
// difficulty, one line per parameter "bJ = START1 START2 CERTIFIED SD",
// the certified residual sum of squares, the degrees of freedom, the number
// of observations, and after the header line "Data: y x" (or "y x1 x2") the
// observations, response first. The name must be one of the 27 StRD
// problems of nist/nist_functions.hpp, with that function's number of
// parameters and predictors.
//
// Errors throw models::InputError naming FILE:LINE and the offending token.
#pragma once

#include <filesystem>
#include <istream>
#include <span>
#include <string>
#include <vector>

namespace alidade::nist {

enum class NistDifficulty { lower, average, higher };

struct NistDataset {
  std::string name;  // "Misra1a"
  std::string file;  // as given to the reader
  NistDifficulty difficulty = NistDifficulty::lower;
  std::vector<double> start1;            // p values
  std::vector<double> start2;            // p values
  std::vector<double> certified_values;  // p values
  std::vector<double> certified_sds;     // p values
  double residual_sum_of_squares = 0;
  // As printed. Rat43.dat prints 9 where n - p = 11; its certified residual
  // standard deviation and standard deviations use n - p.
  int degrees_of_freedom = 0;
  int predictor_count = 0;  // k
  std::vector<double> y;    // n observed responses
  std::vector<double> x;    // n * k predictors, observation after observation

  int parameter_count() const { return static_cast<int>(certified_values.size()); }
  int observation_count() const { return static_cast<int>(y.size()); }
  // Start point 1 or 2.
  std::span<const double> start(int which) const { return which == 1 ? start1 : start2; }
  std::span<const double> predictors(int i) const {
    return {x.data() + static_cast<std::size_t>(i) * predictor_count,
            static_cast<std::size_t>(predictor_count)};
  }
};

// `file` names the source in error messages.
NistDataset parse_nist_dataset(std::istream& in, const std::string& file);
NistDataset read_nist_dataset(const std::filesystem::path& path);

}  // namespace alidade::nist
