// The least-squares problem: parameter blocks, observation groups and
// observations with their a priori covariances (a Gauss-Markov model).
//
//   l + v = f(x),   Sigma_ll = sigma0^2 * Q_ll,   minimise v^T P v,  P = Q_ll^-1
//
// Parameters come in small blocks (a photo's 6 exterior orientation
// elements, a point's 3 coordinates, a camera's calibration). Each component
// of a block is free, fixed (held at its value) or weighted (a prior: the
// pseudo-observation x = x_prior with standard deviation prior_sigma, which
// counts as an observation). Blocks of size 3 may be marked `eliminate`
// (tie points): the solver removes them by the Schur complement. An
// observation may touch at most one eliminated block.
//
// An observation touches at most kMaxObservationBlocks (16) parameter blocks
// (normal_terms.hpp): add_observation refuses more, in every build.
//
// Each observation belongs to a group; a group's variance factor scales the
// a priori covariance of all its observations (variance components).
// Storage is flat so that millions of observations cost a few dozen bytes
// each beyond their Jacobians.
#pragma once

#include "alidade/lsq/observation_model.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace alidade::lsq {

using BlockId = std::int32_t;
using GroupId = std::int32_t;
using ModelId = std::int32_t;
using ObservationId = std::int64_t;

enum class ComponentState : std::uint8_t { free, fixed, weighted };

// An observation's model and group, and whether it takes part in the adjustment.
struct ObservationRecord {
  ModelId model;
  GroupId group;
  bool active = true;  // false: rejected (kept, reported, not adjusted)
};

class NormalEquations;

class Problem {
 public:
  // ---- parameter blocks -------------------------------------------------
  // `name` is the block's prefix ("photo.1001"); component names are shared by
  // all blocks of a type ({"X","Y","Z","omega","phi","kappa"}) and give the
  // full names "photo.1001.X". All components start free.
  BlockId add_block(std::string name, std::shared_ptr<const std::vector<std::string>> components,
                    std::span<const double> initial_value, bool eliminate = false);

  // Makes room for `blocks` more parameter blocks of `components` components
  // in all, so that adding them moves no storage. Capacity only: the
  // problem is unchanged.
  void reserve_blocks(std::int64_t blocks, std::int64_t components);

  void set_block_fixed(BlockId block);
  void set_component_state(BlockId block, int component, ComponentState state);
  // A prior on one component: weighted around `prior_value` with `sigma`.
  void set_component_prior(BlockId block, int component, double prior_value, double sigma);

  int block_count() const { return static_cast<int>(block_offset_.size()); }
  int block_size(BlockId b) const { return block_size_[b]; }
  bool is_eliminated(BlockId b) const { return eliminate_[b] != 0; }
  // Covariance keeps the full cofactor matrix of all blocks marked here (not
  // only of the pairs that share an observation), for joint tests over any
  // of them. Meant for the few block-global parameters (calibration, mount,
  // drifts), never for photos or points: each marked component costs one
  // solve with the factor.
  void set_joint_cofactors(BlockId b) { joint_cofactors_[b] = 1; }
  bool has_joint_cofactors(BlockId b) const { return joint_cofactors_[b] != 0; }
  const std::string& block_name(BlockId b) const { return block_name_[b]; }
  std::string component_name(BlockId b, int component) const;
  const std::vector<std::string>& component_names(BlockId b) const { return *components_[b]; }
  ComponentState state(BlockId b, int component) const {
    return state_[block_offset_[b] + component];
  }
  bool is_block_fixed(BlockId b) const;

  std::span<double> values(BlockId b) {
    return {values_.data() + block_offset_[b], size_t(block_size_[b])};
  }
  std::span<const double> values(BlockId b) const {
    return {values_.data() + block_offset_[b], size_t(block_size_[b])};
  }
  double prior_value(BlockId b, int c) const { return prior_value_[block_offset_[b] + c]; }
  double prior_sigma(BlockId b, int c) const { return prior_sigma_[block_offset_[b] + c]; }

  // All parameter values, block after block (block b starts at offset(b)).
  Eigen::Map<Eigen::VectorXd> all_values() {
    return {values_.data(), Eigen::Index(values_.size())};
  }
  Eigen::Map<const Eigen::VectorXd> all_values() const {
    return {values_.data(), Eigen::Index(values_.size())};
  }
  std::int64_t offset(BlockId b) const { return block_offset_[b]; }
  std::int64_t parameter_count() const { return static_cast<std::int64_t>(values_.size()); }

  // ---- groups and models --------------------------------------------------
  GroupId add_group(std::string name);
  int group_count() const { return static_cast<int>(group_name_.size()); }
  const std::string& group_name(GroupId g) const { return group_name_[g]; }
  double variance_factor(GroupId g) const { return variance_factor_[g]; }
  void set_variance_factor(GroupId g, double factor);

  ModelId add_model(std::shared_ptr<const ObservationModel> model);
  const ObservationModel& model(ModelId m) const { return *models_[m]; }
  int model_count() const { return static_cast<int>(models_.size()); }

  // ---- observations -------------------------------------------------------
  // `covariance` is the a priori covariance of the residual components
  // (m x m, symmetric positive definite, in the model's units squared).
  // Both throw std::invalid_argument for an observation the problem cannot
  // hold: more than kMaxObservationBlocks blocks, blocks or data that do not
  // fit the model, more than one eliminated block, an unknown group, a
  // covariance that is not positive definite.
  ObservationId add_observation(ModelId model, std::span<const BlockId> blocks,
                                std::span<const double> data,
                                const Eigen::Ref<const Eigen::MatrixXd>& covariance, GroupId group);
  // Makes room for `observations` more observations touching `block_ids`
  // blocks in all, with `data` data values and `weight_entries` entries of
  // their m x m covariances (m*m each) in all, so that adding millions of
  // observations moves no storage. Capacity only: the problem is unchanged.
  void reserve_observations(std::int64_t observations, std::int64_t block_ids, std::int64_t data,
                            std::int64_t weight_entries);
  // Diagonal covariance from standard deviations.
  ObservationId add_observation_sigmas(ModelId model, std::span<const BlockId> blocks,
                                       std::span<const double> data, std::span<const double> sigmas,
                                       GroupId group);

  std::int64_t observation_count() const { return static_cast<std::int64_t>(observations_.size()); }
  const ObservationRecord& observation(ObservationId i) const { return observations_[i]; }
  std::span<const BlockId> observation_blocks(ObservationId i) const;
  std::span<const double> observation_data(ObservationId i) const;
  int residual_size(ObservationId i) const {
    return models_[observations_[i].model]->residual_size();
  }
  // m x m a priori covariance (without the group's variance factor).
  Eigen::Map<const Eigen::MatrixXd> covariance(ObservationId i) const;
  // W with W^T W = Q_ll^-1 (lower triangular, m x m, without the group factor).
  Eigen::Map<const Eigen::MatrixXd> whitening(ObservationId i) const;
  void set_active(ObservationId i, bool active) { observations_[i].active = active; }
  // Robust reweighting: P_i := factor Q_ll^-1, i.e. W := sqrt(factor) L^-1
  // recomputed from the a priori covariance, which stays as given (factor 1
  // restores the a priori weight). factor must be positive and finite.
  void set_weight_factor(ObservationId i, double factor);

  // Number of active residual components plus weighted parameter components.
  std::int64_t observation_component_count() const;
  // Number of free plus weighted parameter components of non-fixed blocks.
  std::int64_t unknown_count() const;

  // Evaluates observation i at the current values: unwhitened residual (m)
  // and, when `jacobians` is not null, the Jacobian of each touched block
  // (row-major, m x size). Returns false where the model is undefined.
  bool evaluate(ObservationId i, double* residual, double* const* jacobians) const;
  // The same at another state: `values` is laid out like all_values().
  bool evaluate(ObservationId i, const double* values, double* residual,
                double* const* jacobians) const;

 private:
  // Where an observation's block ids, data and m x m weights start in the
  // flat arrays below; the assembly lays its own per-block data out like the
  // block ids.
  struct ObservationStorage {
    std::int64_t blocks;
    std::int64_t data;
    std::int64_t weights;
  };
  friend class NormalEquations;
  std::int64_t blocks_offset(ObservationId i) const { return observation_storage_[i].blocks; }

  void check_observation(const ObservationModel& m, std::span<const BlockId> blocks,
                         std::span<const double> data, GroupId group) const;
  ObservationId store_observation(ModelId model, std::span<const BlockId> blocks,
                                  std::span<const double> data, const double* covariance,
                                  const double* whitening, int m, GroupId group);

  // blocks
  std::vector<std::string> block_name_;
  std::vector<std::shared_ptr<const std::vector<std::string>>> components_;
  std::vector<std::int64_t> block_offset_;
  std::vector<std::int32_t> block_size_;
  std::vector<std::uint8_t> eliminate_;
  std::vector<std::uint8_t> joint_cofactors_;
  std::vector<double> values_;
  std::vector<ComponentState> state_;
  std::vector<double> prior_value_;
  std::vector<double> prior_sigma_;
  // groups and models
  std::vector<std::string> group_name_;
  std::vector<double> variance_factor_;
  std::vector<std::shared_ptr<const ObservationModel>> models_;
  // observations
  std::vector<ObservationRecord> observations_;
  std::vector<ObservationStorage> observation_storage_;
  std::vector<BlockId> observation_block_ids_;
  std::vector<double> observation_data_;
  std::vector<double> covariance_;
  std::vector<double> whitening_;
};

}  // namespace alidade::lsq
