// The precision of an adjustment at a glance, from its parameter and
// observation results (a posteriori sigmas, external reliability):
//
//  - per quantity (photo position X Y Z, photo attitude omega phi kappa, tie
//    point X Y Z) and component: the number of estimated (free or weighted)
//    components, their mean and largest sigma, and the photo or point of the
//    largest; SI (m, rad);
//  - external reliability: per observation group the largest bar-delta0 =
//    delta0 sqrt(1/r_i - 1) (lsq/statistics.hpp) of its active observations,
//    with the observation named. An undetected blunder of the size of an
//    observation's MDB shifts any estimated quantity by at most bar-delta0 of
//    its sigmas, so the largest bar-delta0 of all groups, times a quantity's
//    sigma, bounds the effect of any undetected blunder on it: the bounds on
//    the tie points (per axis, with their largest sigma) and on each estimated
//    auxiliary parameter (with its sigma), SI.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace alidade::models {

struct AdjustmentResult;

struct SigmaSummary {
  std::string quantity;          // "photo position", "photo attitude", "tie point"
  std::string component;         // X, Y, Z, omega, phi, kappa
  int count = 0;                 // estimated components
  double mean = 0, largest = 0;  // sigma, SI
  std::string worst;             // the photo or point ID of the largest
};

struct GroupExternalReliability {
  std::string group;
  double largest = 0;  // bar-delta0, unitless
  std::string photo, point, component;
};

struct BlunderEffect {
  std::string name;  // parameter (docs/results.md) or "tie point X" ...
  double bound = 0;  // SI
};

struct PrecisionSummary {
  std::vector<SigmaSummary> sigmas;
  std::vector<GroupExternalReliability> external;
  double largest_external = 0;            // over all groups
  std::vector<BlunderEffect> tie_points;  // X, Y, Z: largest_external * largest sigma
  std::vector<BlunderEffect> auxiliary;   // largest_external * sigma, estimated ones
};

PrecisionSummary summarise_precision(const AdjustmentResult& result);

}  // namespace alidade::models
