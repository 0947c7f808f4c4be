// Flat storage of blocks, groups and observations; see problem.hpp.
#include "alidade/lsq/problem.hpp"

#include "alidade/base/huge_pages.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

namespace alidade::lsq {

BlockId Problem::add_block(std::string name,
                           std::shared_ptr<const std::vector<std::string>> components,
                           std::span<const double> initial_value, bool eliminate) {
  if (components == nullptr || components->size() != initial_value.size() || initial_value.empty())
    throw std::invalid_argument("add_block: component names and initial value differ in size");
  if (eliminate && initial_value.size() != 3)
    throw std::invalid_argument("add_block: only blocks of size 3 can be eliminated");
  const auto id = static_cast<BlockId>(block_offset_.size());
  block_name_.push_back(std::move(name));
  components_.push_back(std::move(components));
  block_offset_.push_back(static_cast<std::int64_t>(values_.size()));
  block_size_.push_back(static_cast<std::int32_t>(initial_value.size()));
  eliminate_.push_back(eliminate ? 1 : 0);
  joint_cofactors_.push_back(0);
  values_.insert(values_.end(), initial_value.begin(), initial_value.end());
  state_.insert(state_.end(), initial_value.size(), ComponentState::free);
  prior_value_.insert(prior_value_.end(), initial_value.size(), 0.0);
  prior_sigma_.insert(prior_sigma_.end(), initial_value.size(), 0.0);
  return id;
}

namespace {

// Room for `more` elements beyond the current size, in advised memory.
template <class T>
void reserve_more(std::vector<T>& buffer, std::int64_t more) {
  base::reserve_advised(buffer,
                        buffer.size() + static_cast<std::size_t>(std::max<std::int64_t>(more, 0)));
}

}  // namespace

void Problem::reserve_blocks(std::int64_t blocks, std::int64_t components) {
  reserve_more(block_name_, blocks);
  reserve_more(components_, blocks);
  reserve_more(block_offset_, blocks);
  reserve_more(block_size_, blocks);
  reserve_more(eliminate_, blocks);
  reserve_more(joint_cofactors_, blocks);
  reserve_more(values_, components);
  reserve_more(state_, components);
  reserve_more(prior_value_, components);
  reserve_more(prior_sigma_, components);
}

void Problem::reserve_observations(std::int64_t observations, std::int64_t block_ids,
                                   std::int64_t data, std::int64_t weight_entries) {
  reserve_more(observations_, observations);
  reserve_more(observation_storage_, observations);
  reserve_more(observation_block_ids_, block_ids);
  reserve_more(observation_data_, data);
  reserve_more(covariance_, weight_entries);
  reserve_more(whitening_, weight_entries);
}

void Problem::set_block_fixed(BlockId block) {
  for (int c = 0; c < block_size_[block]; ++c) set_component_state(block, c, ComponentState::fixed);
}

void Problem::set_component_state(BlockId block, int component, ComponentState state) {
  assert(component >= 0 && component < block_size_[block]);
  if (state == ComponentState::weighted && !(prior_sigma_[block_offset_[block] + component] > 0))
    throw std::invalid_argument("set_component_state: use set_component_prior for weighted");
  state_[block_offset_[block] + component] = state;
}

void Problem::set_component_prior(BlockId block, int component, double prior_value, double sigma) {
  if (!(sigma > 0) || !std::isfinite(sigma) || !std::isfinite(prior_value))
    throw std::invalid_argument("set_component_prior: sigma must be positive and finite");
  const auto k = block_offset_[block] + component;
  prior_value_[k] = prior_value;
  prior_sigma_[k] = sigma;
  state_[k] = ComponentState::weighted;
}

std::string Problem::component_name(BlockId b, int component) const {
  return block_name_[b] + "." + (*components_[b])[component];
}

bool Problem::is_block_fixed(BlockId b) const {
  for (int c = 0; c < block_size_[b]; ++c)
    if (state(b, c) != ComponentState::fixed) return false;
  return true;
}

GroupId Problem::add_group(std::string name) {
  group_name_.push_back(std::move(name));
  variance_factor_.push_back(1.0);
  return static_cast<GroupId>(group_name_.size() - 1);
}

void Problem::set_variance_factor(GroupId g, double factor) {
  if (!(factor > 0) || !std::isfinite(factor))
    throw std::invalid_argument("set_variance_factor: factor must be positive and finite");
  variance_factor_[g] = factor;
}

ModelId Problem::add_model(std::shared_ptr<const ObservationModel> model) {
  models_.push_back(std::move(model));
  return static_cast<ModelId>(models_.size() - 1);
}

// The checks every observation passes: its blocks' number (at most
// kMaxObservationBlocks, the assembly's and evaluate()'s room) and sizes, at
// most one eliminated block, its data size and its group.
void Problem::check_observation(const ObservationModel& m, std::span<const BlockId> blocks,
                                std::span<const double> data, GroupId group) const {
  if (blocks.size() > static_cast<std::size_t>(kMaxObservationBlocks))
    throw std::invalid_argument("add_observation: a " + m.kind() + " observation touches " +
                                std::to_string(blocks.size()) + " parameter blocks, more than " +
                                std::to_string(kMaxObservationBlocks) + " (kMaxObservationBlocks)");
  const auto sizes = m.block_sizes();
  if (blocks.size() != sizes.size())
    throw std::invalid_argument("add_observation: wrong number of blocks for " + m.kind());
  int eliminated = 0;
  for (size_t k = 0; k < blocks.size(); ++k) {
    if (blocks[k] < 0 || blocks[k] >= block_count() || block_size_[blocks[k]] != sizes[k])
      throw std::invalid_argument("add_observation: block " + std::to_string(k) +
                                  " has the wrong size for " + m.kind());
    eliminated += eliminate_[blocks[k]];
  }
  if (eliminated > 1)
    throw std::invalid_argument("add_observation: touches more than one eliminated block");
  if (static_cast<int>(data.size()) != m.data_size())
    throw std::invalid_argument("add_observation: wrong data size for " + m.kind());
  if (group < 0 || group >= group_count())
    throw std::invalid_argument("add_observation: unknown group");
}

// Appends a checked observation with its m x m covariance and whitening
// (column-major).
ObservationId Problem::store_observation(ModelId model, std::span<const BlockId> blocks,
                                         std::span<const double> data, const double* covariance,
                                         const double* whitening, int m, GroupId group) {
  ObservationRecord record;
  record.model = model;
  record.group = group;
  const ObservationStorage storage{static_cast<std::int64_t>(observation_block_ids_.size()),
                                   static_cast<std::int64_t>(observation_data_.size()),
                                   static_cast<std::int64_t>(covariance_.size())};
  observation_block_ids_.insert(observation_block_ids_.end(), blocks.begin(), blocks.end());
  observation_data_.insert(observation_data_.end(), data.begin(), data.end());
  covariance_.insert(covariance_.end(), covariance, covariance + m * m);
  whitening_.insert(whitening_.end(), whitening, whitening + m * m);
  observations_.push_back(record);
  observation_storage_.push_back(storage);
  return static_cast<ObservationId>(observations_.size() - 1);
}

ObservationId Problem::add_observation(ModelId model, std::span<const BlockId> blocks,
                                       std::span<const double> data,
                                       const Eigen::Ref<const Eigen::MatrixXd>& covariance,
                                       GroupId group) {
  const ObservationModel& m = *models_.at(model);
  check_observation(m, blocks, data, group);
  const int n = m.residual_size();
  if (covariance.rows() != n || covariance.cols() != n)
    throw std::invalid_argument("add_observation: covariance has the wrong size for " + m.kind());
  const Eigen::MatrixXd sym = 0.5 * (covariance + covariance.transpose());
  Eigen::LLT<Eigen::MatrixXd> llt(sym);
  if (llt.info() != Eigen::Success || !sym.allFinite())
    throw std::invalid_argument("add_observation: covariance is not positive definite");
  const Eigen::MatrixXd whitening =
      llt.matrixL().solve(Eigen::MatrixXd::Identity(n, n));  // W = L^-1, W^T W = Sigma^-1
  return store_observation(model, blocks, data, sym.data(), whitening.data(), n, group);
}

// The diagonal case of add_observation without its dense algebra:
// Sigma = diag(sigma^2), W = diag(1 / sqrt(sigma^2)) (the Cholesky factor's
// inverse as add_observation computes it, to the last bit).
ObservationId Problem::add_observation_sigmas(ModelId model, std::span<const BlockId> blocks,
                                              std::span<const double> data,
                                              std::span<const double> sigmas, GroupId group) {
  const ObservationModel& m = *models_.at(model);
  check_observation(m, blocks, data, group);
  const int n = m.residual_size();
  if (static_cast<int>(sigmas.size()) != n)
    throw std::invalid_argument("add_observation: covariance has the wrong size for " + m.kind());
  constexpr int kStackSize = 6;  // image, GPS and IMU observations: 2 or 3 components
  std::vector<double> heap;
  double stack[2 * kStackSize * kStackSize];
  double* covariance = stack;
  if (n > kStackSize) {
    heap.resize(2 * static_cast<size_t>(n) * n);
    covariance = heap.data();
  }
  double* whitening = covariance + n * n;
  std::fill(covariance, covariance + 2 * n * n, 0.0);
  for (int k = 0; k < n; ++k) {
    if (!(sigmas[k] > 0) || !std::isfinite(sigmas[k]))
      throw std::invalid_argument("add_observation_sigmas: sigma must be positive and finite");
    covariance[k * n + k] = sigmas[k] * sigmas[k];
    whitening[k * n + k] = 1.0 / std::sqrt(covariance[k * n + k]);
  }
  return store_observation(model, blocks, data, covariance, whitening, n, group);
}

std::span<const BlockId> Problem::observation_blocks(ObservationId i) const {
  return {observation_block_ids_.data() + observation_storage_[i].blocks,
          models_[observations_[i].model]->block_sizes().size()};
}

std::span<const double> Problem::observation_data(ObservationId i) const {
  return {observation_data_.data() + observation_storage_[i].data,
          static_cast<size_t>(models_[observations_[i].model]->data_size())};
}

Eigen::Map<const Eigen::MatrixXd> Problem::covariance(ObservationId i) const {
  const int n = residual_size(i);
  return {covariance_.data() + observation_storage_[i].weights, n, n};
}

Eigen::Map<const Eigen::MatrixXd> Problem::whitening(ObservationId i) const {
  const int n = residual_size(i);
  return {whitening_.data() + observation_storage_[i].weights, n, n};
}

void Problem::set_weight_factor(ObservationId i, double factor) {
  if (!(factor > 0) || !std::isfinite(factor))
    throw std::invalid_argument("set_weight_factor: factor must be positive and finite");
  const int n = residual_size(i);
  Eigen::LLT<Eigen::MatrixXd> llt(Eigen::MatrixXd(covariance(i)));
  Eigen::Map<Eigen::MatrixXd>(whitening_.data() + observation_storage_[i].weights, n, n) =
      std::sqrt(factor) * llt.matrixL().solve(Eigen::MatrixXd::Identity(n, n));
}

std::int64_t Problem::observation_component_count() const {
  std::int64_t count = 0;
  for (const auto& r : observations_)
    if (r.active) count += models_[r.model]->residual_size();
  for (BlockId b = 0; b < block_count(); ++b)
    for (int c = 0; c < block_size_[b]; ++c)
      if (state(b, c) == ComponentState::weighted) ++count;
  return count;
}

std::int64_t Problem::unknown_count() const {
  std::int64_t count = 0;
  for (auto s : state_)
    if (s != ComponentState::fixed) ++count;
  return count;
}

bool Problem::evaluate(ObservationId i, double* residual, double* const* jacobians) const {
  return evaluate(i, values_.data(), residual, jacobians);
}

bool Problem::evaluate(ObservationId i, const double* values, double* residual,
                       double* const* jacobians) const {
  const ObservationModel& m = *models_[observations_[i].model];
  const auto blocks = observation_blocks(i);
  // check_observation let no observation with more blocks in.
  const double* block_values[kMaxObservationBlocks];
  for (size_t k = 0; k < blocks.size(); ++k) block_values[k] = values + block_offset_[blocks[k]];
  return m.evaluate(observation_data_.data() + observation_storage_[i].data, block_values, residual,
                    jacobians);
}

}  // namespace alidade::lsq
