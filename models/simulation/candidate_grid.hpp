// Candidate points bucketed on a square grid of the tangent plane, so that
// the candidates near a photo's nadir are found without visiting all of them
// (the simulator's cost stays proportional to the observations).
#pragma once

#include "alidade/models/simulation/flight_plan.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace alidade::models::simulation {

class CandidateGrid {
 public:
  CandidateGrid(const std::vector<Candidate>& candidates, double cell_m) : cell_m_(cell_m) {
    lo_ = hi_ = candidates.empty() ? Eigen::Vector2d::Zero() : candidates.front().en_m;
    for (const Candidate& c : candidates) {
      lo_ = lo_.cwiseMin(c.en_m);
      hi_ = hi_.cwiseMax(c.en_m);
    }
    columns_ = cell(hi_.x() - lo_.x()) + 1;
    rows_ = cell(hi_.y() - lo_.y()) + 1;
    start_.assign(static_cast<std::size_t>(columns_) * rows_ + 1, 0);
    for (const Candidate& c : candidates) ++start_[bucket(c.en_m) + 1];
    for (std::size_t b = 1; b < start_.size(); ++b) start_[b] += start_[b - 1];
    members_.resize(candidates.size());
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t k = 0; k < candidates.size(); ++k)  // ascending within each bucket
      members_[fill[bucket(candidates[k].en_m)]++] = k;
  }

  // Indices, ascending, of the candidates within radius_m of en_m.
  void within(const std::vector<Candidate>& candidates, const Eigen::Vector2d& en_m,
              double radius_m, std::vector<std::size_t>& out) const {
    out.clear();
    const int c0 = std::max(0, cell(en_m.x() - radius_m - lo_.x()));
    const int c1 = std::min(columns_ - 1, cell(en_m.x() + radius_m - lo_.x()));
    const int r0 = std::max(0, cell(en_m.y() - radius_m - lo_.y()));
    const int r1 = std::min(rows_ - 1, cell(en_m.y() + radius_m - lo_.y()));
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) {
        const std::size_t b = static_cast<std::size_t>(r) * columns_ + c;
        for (std::size_t m = start_[b]; m < start_[b + 1]; ++m)
          if ((candidates[members_[m]].en_m - en_m).norm() <= radius_m) out.push_back(members_[m]);
      }
    std::sort(out.begin(), out.end());
  }

 private:
  int cell(double offset_m) const {
    // Clamped so that an unbounded radius stays within int.
    return static_cast<int>(std::floor(std::clamp(offset_m / cell_m_, -1.0, 1e8)));
  }
  std::size_t bucket(const Eigen::Vector2d& en_m) const {
    return static_cast<std::size_t>(cell(en_m.y() - lo_.y())) * columns_ + cell(en_m.x() - lo_.x());
  }

  double cell_m_;
  Eigen::Vector2d lo_, hi_;
  int columns_ = 1, rows_ = 1;
  std::vector<std::size_t> start_;    // bucket b holds members_[start_[b] .. start_[b + 1])
  std::vector<std::size_t> members_;  // candidate indices, bucket after bucket
};

}  // namespace alidade::models::simulation
