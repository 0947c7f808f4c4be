// The precision of an adjustment at a glance, from its parameter and
// observation results (a posteriori sigmas, external reliability):
//
//  - per quantity (photo position X Y Z, photo attitude omega phi kappa, tie
//    point X Y Z) and component: the number of estimated (free or weighted)
//    components, their mean and largest sigma, and the photo or point of the
//    largest; SI (m, rad);
//  - external reliability: per observation group the largest bar-delta0 =
//    delta0 sqrt(1/r_i - 1) (lsq/statistics.hpp) of the components of its
//    active observations with a redundancy number r_i of at least
//    kMinControlledRedundancy, with the observation named, and the number of
//    components below it: those are uncontrolled (a blunder in them barely
//    shows in any residual, e.g. the y-parallax of a point in two photos),
//    bar-delta0 grows without bound as r_i -> 0 and says no more than that. An undetected blunder
//    of the size of an observation's MDB shifts any estimated quantity by at most bar-delta0 of its
//    sigmas, so the largest bar-delta0 of all groups, times a quantity's sigma, bounds the effect
//    of any undetected blunder on it: the bounds on the tie points (per axis, with their largest
//    sigma) and on each estimated auxiliary parameter (with its sigma), SI.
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

inline constexpr double kMinControlledRedundancy = 0.01;

struct GroupExternalReliability {
  std::string group;
  double largest = 0;  // bar-delta0 of the controlled components, unitless
  std::string photo, point, component;
  int uncontrolled = 0;  // components with r_i < kMinControlledRedundancy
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
