// The options several sub-commands share; see shared_options.hpp.
#include "alidade/cli/shared_options.hpp"

#include "alidade/base/thread_policy.hpp"
#include "alidade/io/project/quantity.hpp"
#include "alidade/models/input_error.hpp"

#include <fmt/core.h>

#include <map>

namespace alidade::cli {

int thread_count(const char* command, int requested) {
  const int threads = base::use_threads(requested);
  if (requested > threads)
    fmt::print(stderr, "alidade {}: --threads {} but {} processors: running on {} threads\n",
               command, requested, threads, threads);
  return threads;
}

void add_factorization_option(CLI::App& command, lsq::Factorization& factorization) {
  static const std::map<std::string, lsq::Factorization> kChoices{
      {"tree", lsq::Factorization::tree}, {"cholmod", lsq::Factorization::cholmod}};
  command
      .add_option_function<std::string>(
          "--factorization",
          [&factorization](const std::string& name) { factorization = kChoices.at(name); },
          "numeric sparse Cholesky factorisation: tree (tree-parallel, the default) or cholmod "
          "(CHOLMOD's own); both give the same estimates")
      ->check(CLI::IsMember({"tree", "cholmod"}))
      ->type_name("NAME")
      ->default_str("tree");
}

double pixel_size_m(const std::string& text) {
  try {
    const double size = io::parse_quantity(text, io::Kind::image, io::Units{}, {});
    if (size > 0) return size;
  } catch (const models::InputError&) {
  }
  throw models::InputError({}, "--pixel-size takes a positive image length, e.g. 4.6um", text);
}

}  // namespace alidade::cli
