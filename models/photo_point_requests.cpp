// Photo and point requests of `estimate` and `fix`; see photo_point_requests.hpp.
#include "alidade/models/photo_point_requests.hpp"

#include <algorithm>
#include <cstdint>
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
    const bool any =
        !block.fixes.empty() ||
        std::any_of(block.estimates.begin(), block.estimates.end(),
                    [](const EstimateRequest& r) { return names_photo_or_point(r.name); });
    if (!any) return;
    for (const auto* list : {&built.photo, &built.point})
      for (const lsq::BlockId b : *list)
        if (b >= 0) block_of_name_.emplace(built.problem.block_name(b), b);
  }

  void apply() {
    for (const EstimateRequest& request : block_.estimates)
      if (names_photo_or_point(request.name)) estimate(request);
    for (const FixRequest& request : block_.fixes)
      if (names_photo_or_point(request.name)) fix(request);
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
      estimated_at_.emplace(problem.offset(target.block) + c, request.where);
      if (request.sigma)
        problem.set_component_prior(target.block, c, problem.values(target.block)[c],
                                    *request.sigma);
    }
  }

  void fix(const FixRequest& request) {
    const Target target = resolve(request.name, request.where);
    lsq::Problem& problem = built_.problem;
    for (const int c : components(target)) {
      const std::int64_t k = problem.offset(target.block) + c;
      const std::string full = problem.component_name(target.block, c);
      if (const auto estimated = estimated_at_.find(k); estimated != estimated_at_.end())
        throw InputError(request.where, "fixed here but estimated at " + at(estimated->second),
                         full);
      if (const auto fixed = fixed_at_.find(k); fixed != fixed_at_.end())
        throw InputError(request.where, "fixed twice, first at " + at(fixed->second), full);
      fixed_at_.emplace(k, request.where);
      problem.set_component_state(target.block, c, lsq::ComponentState::fixed);
    }
  }

  const Block& block_;
  BlockProblem& built_;
  std::unordered_map<std::string, lsq::BlockId> block_of_name_;
  // Where each requested lsq component (by offset) was fixed or estimated.
  std::unordered_map<std::int64_t, SourceLocation> fixed_at_, estimated_at_;
};

}  // namespace

bool names_photo_or_point(std::string_view name) {
  return name.starts_with("photo.") || name.starts_with("point.");
}

void apply_photo_point_requests(const Block& block, BlockProblem& built) {
  Requests(block, built).apply();
}

}  // namespace alidade::models
