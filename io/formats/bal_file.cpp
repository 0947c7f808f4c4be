// BAL reader and problem builder (see bal_file.hpp).
#include "alidade/io/formats/bal_file.hpp"
#include "alidade/io/formats/bzip2_decompression.hpp"

#include "alidade/models/input_error.hpp"
#include "alidade/models/observations/bal_camera_observation.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>

namespace alidade::io {
namespace {

using models::InputError;
using models::SourceLocation;

// Whitespace-separated tokens with the line each one is on.
class Tokens {
 public:
  Tokens(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  SourceLocation here() const { return {file_, line_}; }

  double number(const char* what) {
    double value = 0;
    if (!parse_next(what, value) || !std::isfinite(value))
      throw InputError(here(), std::string("expected a finite number for ") + what, last_token());
    return value;
  }

  int index(const char* what, int lower, int upper_exclusive) {
    long value = 0;
    if (!parse_next(what, value))
      throw InputError(here(), std::string("expected an integer for ") + what, last_token());
    if (value < lower || value >= upper_exclusive)
      throw InputError(here(),
                       std::string(what) + " out of range [" + std::to_string(lower) + ", " +
                           std::to_string(upper_exclusive) + ")",
                       last_token());
    return static_cast<int>(value);
  }

  void expect_end() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ < text_.size())
      throw InputError(
          here(), "unexpected text after the last point",
          std::string(text_.substr(pos_, text_.find_first_of(" \t\r\n", pos_) - pos_)));
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

  // To the next token; an error naming `what` at the end of the text.
  void skip_space(const char* what) {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ == text_.size())  // at the end of the text: name the line of the last token
      throw InputError({file_, last_token_line_}, std::string("missing ") + what);
    last_token_line_ = line_;
  }

  // The next token into `value` when std::from_chars reads all of it (the
  // position then after it; else unchanged, at the token).
  template <class T>
  bool parse_next(const char* what, T& value) {
    skip_space(what);
    token_start_ = pos_;
    const char* begin = text_.data() + pos_;
    const char* end = text_.data() + text_.size();
    const auto [stop, error] = std::from_chars(begin, end, value);
    if (error != std::errc() || (stop != end && !is_space(*stop))) return false;
    pos_ += static_cast<size_t>(stop - begin);
    return true;
  }

  // The text of the token parse_next read last, for messages.
  std::string last_token() const {
    size_t end = token_start_;
    while (end < text_.size() && !is_space(text_[end])) ++end;
    return std::string(text_.substr(token_start_, end - token_start_));
  }

  std::string_view text_;
  const std::string& file_;
  size_t pos_ = 0;
  size_t token_start_ = 0;
  int line_ = 1;
  int last_token_line_ = 1;
};

// Minimal constraints of the datum (see make_bal_problem in bal_file.hpp).
void hold_datum(const BalProblem& bal, const std::vector<lsq::BlockId>& cameras,
                lsq::Problem& problem) {
  for (int c = 0; c < 6; ++c)
    problem.set_component_state(cameras[0], c, lsq::ComponentState::fixed);
  const auto centre_and_rotation = [&](int camera, Eigen::Matrix3d& R) {
    const Eigen::Map<const Eigen::Vector3d> w(bal.cameras.data() + 9 * size_t(camera));
    const Eigen::Map<const Eigen::Vector3d> t(bal.cameras.data() + 9 * size_t(camera) + 3);
    R = models::angle_axis_matrix(w, nullptr);
    return Eigen::Vector3d(-R.transpose() * t);
  };
  Eigen::Matrix3d R;
  const Eigen::Vector3d c0 = centre_and_rotation(0, R);
  int farthest = 0;
  double largest_distance2 = 0;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  // R_j (C_j - C_0)
  for (int j = 1; j < bal.camera_count; ++j) {
    const Eigen::Vector3d d = centre_and_rotation(j, R) - c0;
    if (d.squaredNorm() <= largest_distance2) continue;
    farthest = j;
    largest_distance2 = d.squaredNorm();
    direction = R * d;
  }
  if (farthest == 0) return;
  int component = 0;
  direction.cwiseAbs().maxCoeff(&component);
  problem.set_component_state(cameras[farthest], 3 + component, lsq::ComponentState::fixed);
}

}  // namespace

BalProblem parse_bal(std::string_view text, const std::string& file) {
  Tokens tokens(text, file);
  BalProblem bal;
  bal.file = file;
  constexpr int kMax = 1 << 30;
  bal.camera_count = tokens.index("number of cameras", 1, kMax);
  bal.point_count = tokens.index("number of points", 1, kMax);
  const int n_obs = tokens.index("number of observations", 1, kMax);
  bal.observations.resize(n_obs);
  for (auto& o : bal.observations) {
    o.camera = tokens.index("camera index", 0, bal.camera_count);
    o.point = tokens.index("point index", 0, bal.point_count);
    o.x = tokens.number("observed x");
    o.y = tokens.number("observed y");
  }
  bal.cameras.resize(9 * static_cast<size_t>(bal.camera_count));
  for (double& v : bal.cameras) v = tokens.number("camera parameter");
  bal.points.resize(3 * static_cast<size_t>(bal.point_count));
  for (double& v : bal.points) v = tokens.number("point coordinate");
  tokens.expect_end();
  return bal;
}

BalProblem read_bal_file(const std::filesystem::path& path, int threads) {
  const std::string file = path.string();
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(std::fopen(file.c_str(), "rb"), &std::fclose);
  if (!in) throw InputError({file, 0}, "cannot open the file");
  std::vector<unsigned char> bytes;
  unsigned char buffer[1 << 16];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, in.get())) > 0)
    bytes.insert(bytes.end(), buffer, buffer + n);
  if (std::ferror(in.get())) throw InputError({file, 0}, "cannot read the file");
  if (!is_bzip2(bytes))
    return parse_bal(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                     file);
  return parse_bal(decompress_bzip2(bytes, file, threads), file);
}

lsq::Problem make_bal_problem(const BalProblem& bal) {
  static const auto camera_components = std::make_shared<const std::vector<std::string>>(
      std::vector<std::string>{"wx", "wy", "wz", "tx", "ty", "tz", "f", "k1", "k2"});
  static const auto point_components =
      std::make_shared<const std::vector<std::string>>(std::vector<std::string>{"X", "Y", "Z"});
  lsq::Problem problem;
  std::vector<lsq::BlockId> cameras(bal.camera_count), points(bal.point_count);
  for (int c = 0; c < bal.camera_count; ++c)
    cameras[c] = problem.add_block("camera." + std::to_string(c), camera_components,
                                   std::span(bal.cameras).subspan(9 * size_t(c), 9));
  for (int p = 0; p < bal.point_count; ++p)
    points[p] = problem.add_block("point." + std::to_string(p), point_components,
                                  std::span(bal.points).subspan(3 * size_t(p), 3),
                                  /*eliminate=*/true);
  const lsq::ModelId model =
      problem.add_model(std::make_shared<models::BalCameraObservationModel>());
  const lsq::GroupId group = problem.add_group("image");
  const double sigmas[] = {1.0, 1.0};
  for (const BalObservation& o : bal.observations) {
    const lsq::BlockId blocks[] = {cameras[o.camera], points[o.point]};
    const models::BalObservationData data{.xy_px = Eigen::Vector2d(o.x, o.y)};
    problem.add_observation_sigmas(model, blocks, data.to_array(), sigmas, group);
  }
  hold_datum(bal, cameras, problem);
  return problem;
}

}  // namespace alidade::io
