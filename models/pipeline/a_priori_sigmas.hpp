// The a priori standard deviations in use per observation group, and where
// they come from. Per component of the full set of the group's kind
// (models/observations/observation_kind.hpp) the smallest and largest a priori
// sigma of the group's observations (sqrt of the diagonal of their a priori
// covariance, before the group's variance factor), SI (m, rad); NaN for a
// component no observation of the group has.
//
// Source: "uniform: the sigma record at FILE:LINE" or "uniform: the built-in
// default" when every observation of the group has the same sigma per
// component (the `sigma` record's or the built-in default of the records that
// give none, docs/project-format.md); otherwise "per record: sigma= or cov= of
// the observation records, the default for the others"; for the calibration
// prior "the covariance of FILE (calibration ... weighted), with its
// correlations".
#pragma once

#include "alidade/models/problem_builder.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace alidade::models {

struct AdjustmentResult;

struct GroupSigmas {
  std::string group;  // image.CAMERA, gps, imu, control, calibration
  std::int64_t observations = 0;
  std::vector<double> smallest, largest;  // per component of the kind's full set, SI
  double variance_factor = 1;             // in use for the final adjustment
  std::string source;
};

// From the problem's a priori covariances and the result's observations
// (AdjustmentResult::observations, in the order of the problem's observations).
std::vector<GroupSigmas> a_priori_sigmas(const BlockProblem& built, const AdjustmentResult& result);

}  // namespace alidade::models
