// The guard on rejections (see rejection_guard.hpp).
#include "alidade/models/pipeline/rejection_guard.hpp"

#include "alidade/lsq/distributions.hpp"
#include "alidade/models/observations/observation_kind.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace alidade::models {
namespace {

constexpr std::int64_t kFewestClustered = 3;
constexpr double kClusterShare = 0.5;       // of all rejections (or of the photo's observations)
constexpr double kSmallGroupShare = 0.25;   // of all observations
constexpr double kBoundProbability = 1e-3;  // P(X > upper bound) under H0

struct Tally {
  std::vector<std::int64_t> total, rejected;
  void count(std::size_t k, bool is_rejected) {
    if (k >= total.size()) total.resize(k + 1, 0), rejected.resize(k + 1, 0);
    ++total[k];
    if (is_rejected) ++rejected[k];
  }
};

std::string percent(double share) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f %%", 100 * share);
  return text;
}

void warn_groups(const lsq::Problem& problem, const Tally& groups, double max_share,
                 Warnings& warnings) {
  for (std::size_t g = 0; g < groups.total.size(); ++g) {
    const double share =
        static_cast<double>(groups.rejected[g]) / static_cast<double>(groups.total[g]);
    if (groups.rejected[g] < 2 || share <= max_share) continue;
    warnings.push_back(
        {"group_rejections",
         "group " + problem.group_name(static_cast<lsq::GroupId>(g)) + " lost " +
             std::to_string(groups.rejected[g]) + " of its " + std::to_string(groups.total[g]) +
             " observations (" + percent(share) + ") to rejections, more than max_rejected_share " +
             percent(max_share) +
             ": a systematic error of the whole group (angles swapped or in another unit, a "
             "wrong sign, sigma or lever arm) rather than blunders; the estimates and the global "
             "test rest on what is left of the group and are not to be trusted"});
  }
}

void warn_photos(const Block& block, const Tally& photos, std::int64_t all_rejected,
                 Warnings& warnings) {
  for (std::size_t p = 0; p < photos.rejected.size(); ++p) {
    const std::int64_t k = photos.rejected[p];
    if (k < kFewestClustered) continue;
    const bool of_all = static_cast<double>(k) >= kClusterShare * static_cast<double>(all_rejected);
    const bool of_photo =
        static_cast<double>(k) > kClusterShare * static_cast<double>(photos.total[p]);
    if (!of_all && !of_photo) continue;
    warnings.push_back({"photo_rejections",
                        location_prefix(block.photos[p].where) + "photo " + block.photos[p].id +
                            ": " + std::to_string(k) + " of the " + std::to_string(all_rejected) +
                            " rejections fall on its " + std::to_string(photos.total[p]) +
                            " observations: the photo rather than its points is wrong (its ID, "
                            "camera or mount assigned wrongly, its image coordinates mirrored, "
                            "its GPS/IMU epoch of another photo?)"});
  }
}

void warn_sensors(const lsq::Problem& problem, const Tally& groups, std::int64_t all_rejected,
                  std::int64_t all_observations, Warnings& warnings) {
  if (all_rejected < kFewestClustered) return;
  for (std::size_t g = 0; g < groups.total.size(); ++g) {
    const double of_rejections =
        static_cast<double>(groups.rejected[g]) / static_cast<double>(all_rejected);
    const double of_observations =
        static_cast<double>(groups.total[g]) / static_cast<double>(all_observations);
    if (of_rejections <= kClusterShare || of_observations >= kSmallGroupShare) continue;
    warnings.push_back(
        {"sensor_rejections",
         "rejections cluster on group " + problem.group_name(static_cast<lsq::GroupId>(g)) + ": " +
             std::to_string(groups.rejected[g]) + " of the " + std::to_string(all_rejected) +
             " rejections in a group holding " + percent(of_observations) +
             " of the observations: that sensor's data or model is wrong (units, axes, sign, "
             "lever arm, synchronisation) rather than single observations"});
  }
}

void warn_count(const RejectionCheck& check, Warnings& warnings) {
  if (check.rejected <= check.upper_bound) return;
  char text[512];
  std::snprintf(text, sizeof text,
                "%lld observations rejected where alpha0 = %g alone rejects about %.1f of the "
                "%lld tested components (at most %lld with probability 99.9 %%): they are not "
                "chance: a few may be blunders, but many, or alike ones, point at a systematic "
                "error or a priori sigmas too small",
                static_cast<long long>(check.rejected), check.alpha0, check.expected,
                static_cast<long long>(check.tested), static_cast<long long>(check.upper_bound));
  warnings.push_back({"too_many_rejections", text});
}

}  // namespace

std::int64_t binomial_upper_bound(std::int64_t n, double p) {
  if (n <= 0) return 0;
  // P(X > k) = P(X >= k + 1) = I_p(k + 1, n - k), decreasing in k.
  auto k = static_cast<std::int64_t>(std::floor(static_cast<double>(n) * p));
  while (k < n && lsq::regularized_beta(p, static_cast<double>(k + 1), static_cast<double>(n - k)) >
                      kBoundProbability)
    ++k;
  return k;
}

void guard_rejections(const BlockProblem& built, AdjustmentResult& result) {
  if (!result.block.adjust.snooping) return;
  const lsq::Problem& problem = built.problem;
  Tally groups, photos;
  RejectionCheck& check = result.rejection_check;
  check.performed = true;
  check.alpha0 = result.settings.alpha0;
  for (lsq::ObservationId i = 0; i < problem.observation_count(); ++i) {
    const bool rejected = !problem.observation(i).active;
    groups.count(static_cast<std::size_t>(problem.observation(i).group), rejected);
    const ObservationSource& source = built.source[static_cast<std::size_t>(i)];
    if (const int p = describe(source.kind).photo(result.block, source.index); p >= 0)
      photos.count(static_cast<std::size_t>(p), rejected);
    check.tested += problem.residual_size(i);
    check.rejected += rejected ? 1 : 0;
  }
  check.expected = check.alpha0 * static_cast<double>(check.tested);
  check.upper_bound = binomial_upper_bound(check.tested, check.alpha0);
  Warnings& warnings = result.warnings;
  warn_groups(problem, groups, result.block.adjust.max_rejected_share, warnings);
  warn_photos(result.block, photos, check.rejected, warnings);
  warn_sensors(problem, groups, check.rejected, problem.observation_count(), warnings);
  warn_count(check, warnings);
}

}  // namespace alidade::models
