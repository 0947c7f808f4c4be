// Weight functions of robust (M-) estimation by iteratively reweighted least
// squares. Each maps the standardised residual of an observation, t >= 0,
// to a factor w in (0, 1] on its a priori weight, P_i -> w P_i:
//
//   Huber (1964)             w(t) = 1               for t <= k,
//                            w(t) = k / t           for t >  k        (default k = 1.5)
//   Danish (Krarup, Juhl     w(t) = 1               for t <= c,
//   and Kubik 1980)          w(t) = exp(1 - (t/c)^2) for t >  c       (default c = 3)
//
// Both are continuous at the threshold and non-increasing in t. Published
// variants of the Danish method differ in the decay beyond c; the form
// used here is the usual exp(-(t/c)^2) scaled by e so that w(c) = 1. Huber's
// function bounds the influence t w(t) at k; the Danish one is
// redescending (t w(t) -> 0), so a gross error ends with a weight near 0.
// Weights are floored at `floor` (default 1e-6: a floored observation
// counts as if its sigma were 1000 times larger) so that every observation
// keeps its place in the normal equations and its geometry determined.
//
// The standardised residual uses the a priori scale: for a component with
// a priori sigma s_i (its group's variance factor included, a priori
// sigma0 = 1) and redundancy number r_i of the current, reweighted
// adjustment,
//
//   t_i = |v_i| / (s_i sqrt(r_i)) = |w_i| / sqrt(w),
//
// with w_i the Baarda w-test value of the reweighted adjustment (lsq/statistics)
// and w the observation's current weight factor. The second form equals
// the first for uncorrelated components and decorrelates correlated ones.
// Dividing by the reweighted sigma of v instead would shrink t of a
// down-weighted observation by sqrt(w) and let its weight oscillate back;
// with the a priori scale, a down-weighted gross error has r_i -> 1 and t_i
// -> its size in sigmas. An observation of several components (an image
// point, a GPS or IMU epoch) gets one weight, from its largest component:
// the whole measurement is suspect, and one scalar keeps its covariance's
// correlations (W -> sqrt(w) W).
#pragma once

#include "alidade/lsq/statistics.hpp"

#include <string>

namespace alidade::lsq {

enum class RobustFunction { huber, danish };

struct RobustSettings {
  RobustFunction function = RobustFunction::danish;
  double huber_k = 1.5;
  double danish_c = 3.0;
  double floor = 1e-6;
  double constant() const;  // k or c of `function`
  std::string validate() const;
};

double huber_weight(double t, double k);
double danish_weight(double t, double c);
// The weight of `settings.function` at t, floored.
double robust_weight(double t, const RobustSettings& settings);

// t of observation i: the largest |w_c| / sqrt(weight) over its components
// (0 where no component has a finite w-test value).
double standardised_residual(const Reliability& reliability, ObservationId i, double weight);

}  // namespace alidade::lsq
