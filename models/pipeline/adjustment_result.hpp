// Everything the reports show about one adjustment of a block, in SI units
// (metres, radians, seconds; image quantities in metres). The adjustment
// pipeline (models/pipeline/adjust_block) fills it once; report.txt, result.json,
// residuals.csv and the SVG plots render from it alone (one function per
// report section), so no report recomputes anything.
#pragma once

#include "alidade/lsq/solver.hpp"
#include "alidade/lsq/statistics.hpp"
#include "alidade/models/block.hpp"
#include "alidade/models/checks/warning.hpp"
#include "alidade/models/pipeline/a_priori_sigmas.hpp"
#include "alidade/models/pipeline/checkpoint_statistics.hpp"
#include "alidade/models/pipeline/component_statistics.hpp"
#include "alidade/models/pipeline/last_state_summary.hpp"
#include "alidade/models/pipeline/observation_rows.hpp"
#include "alidade/models/pipeline/parameter_state.hpp"
#include "alidade/models/pipeline/point_residuals.hpp"
#include "alidade/models/pipeline/precision_summary.hpp"
#include "alidade/models/pipeline/rejection_check.hpp"
#include "alidade/models/pipeline/run_record.hpp"
#include "alidade/models/problem_builder.hpp"

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <deque>
#include <string>
#include <vector>

namespace alidade::models {

struct ParameterResult {
  std::string name;  // docs/results.md, e.g. mount.m1.boresight.omega
  double value = 0;  // the estimate, SI
  double sigma = 0;  // a posteriori: sigma0 * sqrt(cofactor); 0 when fixed
  ParameterState state = ParameterState::free;
  bool auxiliary = false;  // not a photo or point parameter
  double t_value = 0;      // difference / sigma (free and weighted auxiliary parameters):
                           // H0 "the parameter keeps its given value"
  double given = 0;        // the value given in the project (before the adjustment), SI
  double difference = 0;   // value - given, SI
  double prior_sigma = 0;  // weighted: the a priori sigma, SI; 0 otherwise
};

struct CorrelationResult {
  std::string a, b;
  double rho = 0;
};

struct ObservationResult {
  models::ObservationKind kind{};
  int index = 0;             // into the block's vector of its kind
                             // (models/observations/observation_kind.hpp)
  std::string photo, point;  // IDs (empty where not applicable)
  int group = -1;            // into groups (its lsq group); -1 where not known
  // Per residual row, held inline (models/pipeline/observation_rows.hpp):
  ObservationRows<int> components;   // its index in the kind's full set
  ObservationRows<double> residual;  // v = computed - observed, SI
  ObservationRows<double> sigma;     // a priori sigma incl. the group's variance factor, SI
  ObservationRows<double> redundancy, w, tau, mdb, external;
  double block_test = 0;  // e^T R^-1 e, chi-square with residual.size() dof
  bool rejected = false;  // by data snooping: not in the adjustment, tested as prediction
  double weight = 1;      // robust weight factor in the final adjustment (P -> weight P)
};

struct GroupResult {
  std::string name;        // image.CAMERA, gps, imu, control
  std::int64_t count = 0;  // residual components
  double redundancy = 0;
  double variance_factor = 1;   // in use for the final adjustment
  double estimated_factor = 1;  // Foerstner estimate at the end
  std::vector<double> rms;      // RMS of residuals per component of the full set of the
                                // group's kind, SI; NaN for a component no active
                                // observation of the group has
  bool factor_kept = false;     // vce=on: its redundancy is below the minimum, so it kept
                                // its a priori factor (VarianceComponentResult)
};

struct CheckpointResult {
  std::string point;
  Eigen::Vector3d difference = Eigen::Vector3d::Zero();  // given - intersected, X Y H (frame axes)
  int rays = 0;
  std::string failure;  // non-empty: could not be intersected, and why
  // Direct georeferencing: the a priori sigma of the difference in X Y H,
  // propagated from the GPS, IMU and image sigmas (and a weighted
  // calibration); NaN after an adjustment.
  Eigen::Vector3d predicted_sigma = Eigen::Vector3d::Constant(std::nan(""));
};

// Direct georeferencing: the photos oriented from GPS/IMU and the mean and
// largest of their a priori sigmas per component X Y Z (m), omega phi kappa
// (rad) (models/pipeline/component_statistics.hpp); photos 0 after an adjustment.
struct OrientationPrecision {
  int photos = 0;
  std::array<ComponentStatistics, 6> sigma;
};

struct Rejection {
  int round = 0;  // data-snooping round, 1-based; 0: after robust reweighting
  models::ObservationKind kind{};
  int index = 0;
  std::string photo, point;
  double w = 0;  // the test value that rejected it
  double critical = 0;
};

// An observation that robust reweighting down-weighted (weight < 1).
struct RobustObservation {
  models::ObservationKind kind{};
  int index = 0;
  std::string photo, point;
  std::vector<double> residual;  // v at the end of the reweighting, SI
  std::vector<int> components;   // per residual row its index in the kind's full set
  double test = 0;               // standardised residual t (lsq/robust_weights.hpp)
  double weight = 1;             // its final robust weight factor
  bool rejected = false;         // snooping=on: rejected as t > the w-test's critical value
};

// "off", "huber" or "danish", as in the project file.
inline const char* robust_name(models::Robust robust) {
  switch (robust) {
    case models::Robust::huber:
      return "huber";
    case models::Robust::danish:
      return "danish";
    case models::Robust::off:
      break;
  }
  return "off";
}

// Robust reweighting (adjust robust=huber|danish; models/pipeline/adjust_block.hpp).
struct RobustResult {
  models::Robust function = models::Robust::off;
  double constant = 0;           // Huber's k or the Danish c
  int rounds = 0;                // reweighted re-adjustments
  bool settled = false;          // the weights settled before the round limit
  double largest_change = 0;     // max |w_new - w| of the last round
  bool weights_in_final = true;  // false: snooping=on turned the suspects into rejections
                                 // and the final adjustment has all weights 1
  std::vector<RobustObservation> downweighted;  // ascending weight
};

// Variance component estimation (adjust vce=on; lsq/procedures/variance_components.hpp).
struct VarianceComponentResult {
  bool estimated = false;         // vce=on
  int rounds = 0;                 // re-solves with new factors
  bool settled = false;           // every estimated factor changed by less than 1 % at the end
  double largest_change = 0;      // max |estimate / factor - 1| of the last estimate
  double minimum_redundancy = 0;  // groups with less redundancy keep their a priori factor
  std::vector<std::string> kept;  // those groups
};

struct TestResult {
  std::string hypothesis;  // what was tested, in words
  std::vector<std::string> parameters;
  lsq::HypothesisTest test;
};

struct AdjustmentResult {
  // "adjustment", or "direct georeferencing" (alidade georeference: no
  // adjustment; photos from GPS/IMU, points intersected, sigmas a priori).
  std::string method = "adjustment";
  std::string title;
  std::string project;  // the project file
  models::Frame frame;
  // Counts for the summary.
  std::int64_t photos = 0, points = 0, image_observations = 0, gps_observations = 0,
               imu_observations = 0, control_points = 0, check_points = 0;
  // Image observations of check points: not observations of the adjustment
  // (not in image_observations), compared after it.
  std::int64_t check_point_rays = 0;
  lsq::SolverSummary summary;  // convergence, iterations, log, sigma0, redundancy
  // How the datum is defined: "free", "fixed", "weighted", "observed" or
  // "none", and in words (models/pipeline/free_network_result.hpp).
  std::string datum, datum_detail;
  lsq::TestSettings settings;
  lsq::GlobalTest global_test;
  std::vector<GroupResult> groups;
  std::vector<ParameterResult> parameters;
  std::vector<CorrelationResult> correlations;  // auxiliary pairs with |rho| >= 0.9
  // One allocation per record, not one block for all: a large block's
  // records then take the memory the adjustment freed (the normal equations,
  // Adjustment::release_structure) piece by piece instead of fresh pages.
  std::deque<ObservationResult> observations;
  std::vector<CheckpointResult> checkpoints;
  // Their RMS, mean and largest difference per axis
  // (models/pipeline/checkpoint_statistics.hpp), for every report to format.
  CheckpointStatistics checkpoint_statistics;
  OrientationPrecision orientation_precision;  // direct georeferencing only
  std::vector<Rejection> rejections;
  RobustResult robust;
  VarianceComponentResult variance_components;
  std::vector<TestResult> tests;  // t-tests and drift / boresight F-tests
  // Cofactors of all auxiliary (non-photo, non-point) free or weighted
  // parameters, in the order of `auxiliary_names`, for `alidade test`.
  std::vector<std::string> auxiliary_names;
  Eigen::MatrixXd auxiliary_cofactors;
  models::Block block;  // the block with the adjusted values
  // What is suspect about the project or the run (models/checks/warning.hpp),
  // in the order found: before the adjustment, then after it.
  Warnings warnings;
  RejectionCheck rejection_check;  // snooping=on: rejections against what alpha predicts
  // The production summaries (models/pipeline/production_summaries.hpp).
  std::vector<GroupSigmas> a_priori_sigmas;
  PrecisionSummary precision;
  std::vector<PointResiduals> point_residuals;  // control and check points
  // Not solved: the residual statistics of the last state
  // (models/pipeline/last_state_summary.hpp); empty otherwise.
  LastStateSummary last_state;
  // The run (models/pipeline/run_record.hpp).
  RunInformation run;
  std::vector<SolveRound> rounds;  // the solves of summary.log, labelled
  std::vector<PhaseTime> phases;   // every timed phase, in order
  PhaseTotals phase_totals;        // of `phases`, by name
  IterationTimes iteration_times;  // of summary.log
};

}  // namespace alidade::models
