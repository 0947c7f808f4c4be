// Photo and point requests of `estimate` and `fix`; see photo_point_requests.hpp.
#include "models/photo_point_requests.hpp"

#include <unordered_map>
#include <vector>

namespace alidade::models {
namespace {

// The lsq components a name denotes: a whole block or one component of it.
struct Target {
  lsq::BlockId block = -1;
  int component = -1;  // -1: every component of the block
};

class Requests {
 public:
  Requests(const Block& block, BlockProblem& built) : block_(block), built_(built) {
    for (const auto* list : {&built.photo, &built.point})
      for (const lsq::BlockId b : *list)
        if (b >= 0) block_of_name_.emplace(built.problem.block_name(b), b);
    const auto n = static_cast<std::size_t>(built.problem.parameter_count());
    fixed_at_.resize(n);
    estimated_at_.resize(n);
  }

  void apply() {
    for (const EstimateRequest& request : block_.estimates)
      if (names_photo_or_point(request.name)) estimate(request);
    for (const FixRequest& request : block_.fixes) fix(request);
  }

 private:
  Target resolve(const std::string& name, const SourceLocation& where) const {
    if (const auto found = block_of_name_.find(name); found != block_of_name_.end())
      return {found->second, -1};
    const std::size_t dot = name.rfind('.');
    if (dot != std::string::npos)
      if (const auto found = block_of_name_.find(name.substr(0, dot));
          found != block_of_name_.end()) {
        const auto& components = built_.problem.component_names(found->second);
        for (std::size_t c = 0; c < components.size(); ++c)
          if (components[c] == name.substr(dot + 1)) return {found->second, static_cast<int>(c)};
        throw InputError(where, "unknown component (photo: X Y Z omega phi kappa; point: X Y Z)",
                         name);
      }
    throw InputError(where,
                     "no photo or point of this name in the adjustment (check points and points "
                     "no photo observes are not adjusted)",
                     name);
  }

  std::vector<int> components(const Target& target) const {
    if (target.component >= 0) return {target.component};
    std::vector<int> all(static_cast<std::size_t>(built_.problem.block_size(target.block)));
    for (std::size_t c = 0; c < all.size(); ++c) all[c] = static_cast<int>(c);
    return all;
  }

  static std::string at(const SourceLocation& where) {
    return where.file + ":" + std::to_string(where.line);
  }

  void estimate(const EstimateRequest& request) {
    const Target target = resolve(request.name, request.where);
    lsq::Problem& problem = built_.problem;
    for (const int c : components(target)) {
      const auto k = static_cast<std::size_t>(problem.offset(target.block) + c);
      estimated_at_[k] = request.where;
      if (request.sigma)
        problem.set_component_prior(target.block, c, problem.values(target.block)[c],
                                    *request.sigma);
    }
  }

  void fix(const FixRequest& request) {
    const Target target = resolve(request.name, request.where);
    lsq::Problem& problem = built_.problem;
    for (const int c : components(target)) {
      const auto k = static_cast<std::size_t>(problem.offset(target.block) + c);
      const std::string full = problem.component_name(target.block, c);
      if (estimated_at_[k])
        throw InputError(request.where, "fixed here but estimated at " + at(*estimated_at_[k]),
                         full);
      if (fixed_at_[k])
        throw InputError(request.where, "fixed twice, first at " + at(*fixed_at_[k]), full);
      fixed_at_[k] = request.where;
      problem.set_component_state(target.block, c, lsq::ComponentState::fixed);
    }
  }

  const Block& block_;
  BlockProblem& built_;
  std::unordered_map<std::string, lsq::BlockId> block_of_name_;
  std::vector<std::optional<SourceLocation>> fixed_at_, estimated_at_;  // per lsq component
};

}  // namespace

bool names_photo_or_point(std::string_view name) {
  return name.starts_with("photo.") || name.starts_with("point.");
}

void apply_photo_point_requests(const Block& block, BlockProblem& built) {
  Requests(block, built).apply();
}

}  // namespace alidade::models
