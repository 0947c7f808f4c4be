// Observation-model interface of the engine.
//
// A model is shared by many observations of one kind. For one observation it
// receives that observation's constant data (the measured values and any
// per-observation constants such as a time), the current values of the
// parameter blocks the observation touches, and returns
//
//     residual = f(x) - l          (computed minus observed, unwhitened,
//                                   in the observation's own units)
//
// together with the analytic Jacobians d residual / d block_k, each stored
// row-major with residual_size() rows and block_sizes()[k] columns. The
// engine whitens both with the observation's a priori covariance, so a model
// never sees weights. A null `jacobians` (or a null entry) means "not needed".
//
// evaluate() returns false where the model is undefined at x (a point behind
// the camera, say); the engine then treats the trial state as unusable.
//
// add_normal_terms() is the engine's entry point for the assembly: it
// evaluates one observation and adds its whitened normal-equation terms
// (normal_terms.hpp). Models do not override it: SizedObservationModel
// does so with fixed-size Eigen matrices, the default works with run-time sizes.
#pragma once

#include "alidade/lsq/normal_terms.hpp"

#include <Eigen/Core>

#include <array>
#include <span>
#include <string>
#include <vector>

namespace alidade::lsq {

class ObservationModel {
 public:
  virtual ~ObservationModel() = default;

  // Human-readable kind ("image", "gps", ...) used in messages and reports.
  virtual std::string kind() const = 0;
  // Number of residual components (2 for an image point, 3 for a GPS epoch).
  virtual int residual_size() const = 0;
  // Sizes of the parameter blocks, in the order the observation lists them.
  virtual std::span<const int> block_sizes() const = 0;
  // Number of doubles of per-observation data the model reads.
  virtual int data_size() const = 0;

  virtual bool evaluate(const double* data, const double* const* blocks, double* residual,
                        double* const* jacobians) const = 0;

  // Evaluates the observation described by `targets` and adds its terms there.
  virtual bool add_normal_terms(const NormalTermTargets& targets) const {
    return add_dynamic_terms(*this, targets);
  }
};

// Convenience base for models whose sizes are compile-time constants:
//   class Pinhole : public SizedObservationModel<2, 4, /*blocks*/ 6, 3> {...};
// Derived classes implement evaluate(); Eigen::Map with these constants gives
// fixed-size matrices inside it.
template <int ResidualSize, int DataSize, int... BlockSizes>
class SizedObservationModel : public ObservationModel {
 public:
  static constexpr int kResidualSize = ResidualSize;
  static constexpr int kDataSize = DataSize;
  static constexpr std::array<int, sizeof...(BlockSizes)> kBlockSizes{BlockSizes...};

  int residual_size() const final { return ResidualSize; }
  std::span<const int> block_sizes() const final { return kBlockSizes; }
  int data_size() const final { return DataSize; }

  bool add_normal_terms(const NormalTermTargets& targets) const final {
    return add_fixed_size_terms<ResidualSize, BlockSizes...>(
        [this](const double* data, const double* const* blocks, double* residual,
               double* const* jacobians) { return evaluate(data, blocks, residual, jacobians); },
        targets);
  }

  template <int Block>
  using Jacobian =
      Eigen::Map<Eigen::Matrix<double, ResidualSize, kBlockSizes[Block],
                               (kBlockSizes[Block] == 1 && ResidualSize != 1) ? Eigen::ColMajor
                                                                              : Eigen::RowMajor>>;
};

// Models whose block sizes are known only at run time (a curve fit with p
// parameters, a camera with a chosen calibration set).
class DynamicObservationModel : public ObservationModel {
 public:
  DynamicObservationModel(int residual_size, std::vector<int> block_sizes, int data_size)
      : residual_size_(residual_size),
        block_sizes_(std::move(block_sizes)),
        data_size_(data_size) {}
  int residual_size() const final { return residual_size_; }
  std::span<const int> block_sizes() const final { return block_sizes_; }
  int data_size() const final { return data_size_; }

 private:
  int residual_size_;
  std::vector<int> block_sizes_;
  int data_size_;
};

}  // namespace alidade::lsq
