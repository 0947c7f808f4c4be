// `--factorization tree|cholmod`; see factorization_option.hpp.
#include "alidade/cli/factorization_option.hpp"

#include <map>
#include <string>

namespace alidade::cli {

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

}  // namespace alidade::cli
