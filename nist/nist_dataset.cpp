// NIST StRD file reader: keyword-driven header, then the data block.
#include "alidade/nist/nist_dataset.hpp"

#include "alidade/models/input_error.hpp"
#include "alidade/nist/nist_functions.hpp"

#include <charconv>
#include <fstream>
#include <sstream>
#include <string_view>

namespace alidade::nist {
namespace {

using models::InputError;
using models::SourceLocation;

std::vector<std::string> split(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> tokens;
  for (std::string t; in >> t;) tokens.push_back(t);
  return tokens;
}

bool starts_with(const std::vector<std::string>& tokens,
                 std::initializer_list<std::string_view> words) {
  if (tokens.size() < words.size()) return false;
  std::size_t i = 0;
  for (std::string_view w : words) {
    if (tokens[i++] != w) return false;
  }
  return true;
}

class Parser {
 public:
  Parser(std::string file) : file_(std::move(file)) {}

  SourceLocation here() const { return {file_, line_}; }
  void next_line() { ++line_; }
  int line() const { return line_; }

  double number(const std::vector<std::string>& tokens, std::size_t i, const char* what) const {
    if (i >= tokens.size()) throw InputError(here(), std::string("missing ") + what);
    const std::string& t = tokens[i];
    double value = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (ec != std::errc() || end != t.data() + t.size()) {
      throw InputError(here(), std::string("expected a number for ") + what, t);
    }
    return value;
  }

  int integer(const std::vector<std::string>& tokens, std::size_t i, const char* what) const {
    if (i >= tokens.size()) throw InputError(here(), std::string("missing ") + what);
    const std::string& t = tokens[i];
    int value = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (ec != std::errc() || end != t.data() + t.size() || value < 0) {
      throw InputError(here(), std::string("expected a non-negative integer for ") + what, t);
    }
    return value;
  }

 private:
  std::string file_;
  int line_ = 0;
};

bool is_parameter_label(const std::string& token) {
  if (token.size() < 2 || token[0] != 'b') return false;
  for (std::size_t i = 1; i < token.size(); ++i) {
    if (token[i] < '0' || token[i] > '9') return false;
  }
  return true;
}

// The header keywords and the data block of one file, line after line, then
// the checks that every keyword was there and the model fits.
class DatasetReader {
 public:
  explicit DatasetReader(const std::string& file) : p_(file) { d_.file = file; }

  void read(std::istream& in) {
    for (std::string text; std::getline(in, text);) {
      p_.next_line();
      const std::vector<std::string> t = split(text);
      if (t.empty()) continue;
      if (in_data_)
        read_data_line(t, text);
      else
        read_header_line(t, text);
    }
  }

  NistDataset finish() {
    check_complete();
    check_model();
    return std::move(d_);
  }

 private:
  void read_data_line(const std::vector<std::string>& t, const std::string& text) {
    if (static_cast<int>(t.size()) != d_.predictor_count + 1) {
      throw InputError(p_.here(),
                       "expected " + std::to_string(d_.predictor_count + 1) +
                           " values (response and predictors) on a data line",
                       text);
    }
    d_.y.push_back(p_.number(t, 0, "the response y"));
    for (int j = 1; j <= d_.predictor_count; ++j) d_.x.push_back(p_.number(t, j, "a predictor x"));
  }

  void read_header_line(const std::vector<std::string>& t, const std::string& text) {
    if (starts_with(t, {"Dataset", "Name:"})) {
      if (t.size() < 3) throw InputError(p_.here(), "missing the dataset name");
      d_.name = t[2];
      name_line_ = p_.line();
    } else if (t.size() >= 4 && t[1] == "Level" && t[2] == "of" && t[3] == "Difficulty") {
      read_difficulty(t[0]);
    } else if (is_parameter_label(t[0]) && t.size() >= 2 && t[1] == "=") {
      read_parameter(t, text);
    } else if (starts_with(t, {"Residual", "Sum", "of", "Squares:"})) {
      d_.residual_sum_of_squares = p_.number(t, 4, "the residual sum of squares");
      have_rss_ = true;
    } else if (starts_with(t, {"Degrees", "of", "Freedom:"})) {
      d_.degrees_of_freedom = p_.integer(t, 3, "the degrees of freedom");
      have_dof_ = true;
    } else if (starts_with(t, {"Number", "of", "Observations:"})) {
      observations_ = p_.integer(t, 3, "the number of observations");
    } else if (starts_with(t, {"Data:", "y"})) {
      d_.predictor_count = static_cast<int>(t.size()) - 2;
      if (d_.predictor_count < 1) throw InputError(p_.here(), "no predictor column", text);
      in_data_ = true;
    }
  }

  void read_difficulty(const std::string& level) {
    if (level == "Lower") {
      d_.difficulty = NistDifficulty::lower;
    } else if (level == "Average") {
      d_.difficulty = NistDifficulty::average;
    } else if (level == "Higher") {
      d_.difficulty = NistDifficulty::higher;
    } else {
      throw InputError(p_.here(), "unknown level of difficulty", level);
    }
    have_difficulty_ = true;
  }

  void read_parameter(const std::vector<std::string>& t, const std::string& text) {
    const std::string expected = std::string("b") + std::to_string(d_.certified_values.size() + 1);
    if (t[0] != expected) throw InputError(p_.here(), "expected parameter " + expected, t[0]);
    if (t.size() != 6) {
      throw InputError(p_.here(), "expected 'bJ = START1 START2 CERTIFIED SD'", text);
    }
    d_.start1.push_back(p_.number(t, 2, "start 1"));
    d_.start2.push_back(p_.number(t, 3, "start 2"));
    d_.certified_values.push_back(p_.number(t, 4, "the certified value"));
    d_.certified_sds.push_back(p_.number(t, 5, "the certified standard deviation"));
  }

  void check_complete() const {
    const auto missing = [&](const char* what) {
      return InputError(p_.here(), std::string("end of file without ") + what);
    };
    if (d_.name.empty()) throw missing("'Dataset Name:'");
    if (!have_difficulty_) throw missing("'Level of Difficulty'");
    if (d_.certified_values.empty()) throw missing("parameter lines 'b1 = ...'");
    if (!have_rss_) throw missing("'Residual Sum of Squares:'");
    if (!have_dof_) throw missing("'Degrees of Freedom:'");
    if (observations_ < 0) throw missing("'Number of Observations:'");
    if (!in_data_) throw missing("the data header 'Data: y x'");
    if (d_.observation_count() != observations_) {
      throw InputError(p_.here(), "the file announces " + std::to_string(observations_) +
                                      " observations but holds " +
                                      std::to_string(d_.observation_count()));
    }
  }

  // The named problem's model has the file's parameters and predictors.
  void check_model() const {
    const auto function = nist_function(d_.name);
    const SourceLocation at_name{d_.file, name_line_};
    if (!function)
      throw InputError(at_name, "not a NIST StRD nonlinear regression problem", d_.name);
    if (function->parameter_count() != d_.parameter_count()) {
      throw InputError(at_name, "the model of " + d_.name + " has " +
                                    std::to_string(function->parameter_count()) +
                                    " parameters, the file " +
                                    std::to_string(d_.parameter_count()));
    }
    if (function->predictor_count() != d_.predictor_count) {
      throw InputError(at_name, "the model of " + d_.name + " has " +
                                    std::to_string(function->predictor_count()) +
                                    " predictors, the file " + std::to_string(d_.predictor_count));
    }
  }

  Parser p_;
  NistDataset d_;
  int name_line_ = 0;
  int observations_ = -1;
  bool have_difficulty_ = false, have_rss_ = false, have_dof_ = false, in_data_ = false;
};

}  // namespace

NistDataset parse_nist_dataset(std::istream& in, const std::string& file) {
  DatasetReader reader(file);
  reader.read(in);
  return reader.finish();
}

NistDataset read_nist_dataset(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw models::InputError({path.string(), 0}, "cannot open the file");
  return parse_nist_dataset(in, path.string());
}

}  // namespace alidade::nist
