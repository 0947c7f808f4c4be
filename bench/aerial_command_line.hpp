// The command line both aerial-block benchmarks share (aerial_block.cpp,
// ceres_aerial.cpp): `SPEC [--threads N]` plus each executable's own flags
// (e.g. `--reliability`) and options with a value (e.g. `--factorization
// tree`), and the start both make from it: the problem simulated from SPEC
// (bench/aerial_problem.hpp), its size printed.
#pragma once

#include "aerial_problem.hpp"
#include "alidade/models/input_error.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace alidade::bench {

struct AerialCommandLine {
  std::string spec;
  int threads = 2;
  std::set<std::string> flags;                // the flags given
  std::map<std::string, std::string> values;  // option -> value, of the options given

  bool has(const std::string& flag) const { return flags.count(flag) > 0; }
  std::string value(const std::string& option, const std::string& otherwise) const {
    const auto found = values.find(option);
    return found == values.end() ? otherwise : found->second;
  }
};

// The command line when it is SPEC, --threads N and only the given `flags`
// and `options` (each followed by a value); otherwise prints
// "usage: PROGRAM SPEC [--threads N] USAGE" on stderr and returns nothing.
inline std::optional<AerialCommandLine> parse_aerial_command_line(
    int argc, char** argv, const std::vector<std::string>& flags,
    const std::vector<std::string>& options, const char* usage) {
  AerialCommandLine line;
  auto listed = [](const std::vector<std::string>& names, const char* name) {
    return std::find(names.begin(), names.end(), name) != names.end();
  };
  for (int a = 1; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--threads") && a + 1 < argc) {
      line.threads = std::stoi(argv[++a]);
    } else if (listed(flags, argv[a])) {
      line.flags.insert(argv[a]);
    } else if (listed(options, argv[a]) && a + 1 < argc) {
      line.values[argv[a]] = argv[a + 1];
      ++a;
    } else if (line.spec.empty() && argv[a][0] != '-') {
      line.spec = argv[a];
    } else {
      line.spec.clear();
      break;
    }
  }
  if (line.spec.empty()) {
    fmt::print(stderr, "usage: {} SPEC [--threads N] {}\n", argv[0], usage);
    return std::nullopt;
  }
  return line;
}

// The problem of the spec file, with its photos, points and observations
// printed (`key: value` lines); nothing, with the error on stderr, for a bad
// spec.
inline std::optional<AerialProblem> load_aerial_problem(const std::string& spec) {
  AerialProblem aerial;
  try {
    aerial = make_aerial_problem(spec);
  } catch (const models::InputError& error) {
    fmt::print(stderr, "ERROR: {}\n", error.what());
    return std::nullopt;
  }
  fmt::print("photos: {}\ntie points: {}\ncontrol points: {}\nimage observations: {}\n",
             aerial.photos, aerial.tie_points, aerial.control_points, aerial.image_observations);
  return aerial;
}

}  // namespace alidade::bench
