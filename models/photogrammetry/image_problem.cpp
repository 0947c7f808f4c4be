// Small adjustments of image observations (see image_problem.hpp).
#include "alidade/models/photogrammetry/image_problem.hpp"

#include "alidade/lsq/adjustment.hpp"
#include "alidade/models/observations/image_observation.hpp"

#include <memory>
#include <string>

namespace alidade::models {

namespace {

using Names = std::shared_ptr<const std::vector<std::string>>;

const Names& eo_names() {
  static const Names names = std::make_shared<const std::vector<std::string>>(
      std::vector<std::string>{"X", "Y", "Z", "omega", "phi", "kappa"});
  return names;
}

const Names& xyz_names() {
  static const Names names =
      std::make_shared<const std::vector<std::string>>(std::vector<std::string>{"X", "Y", "Z"});
  return names;
}

Names calibration_names(size_t size) {
  std::vector<std::string> names;
  for (size_t k = 0; k < size; ++k) names.push_back(std::to_string(k));
  return std::make_shared<const std::vector<std::string>>(std::move(names));
}

}  // namespace

ImageProblem::ImageProblem(const BlockCollinearity& collinearity)
    : collinearity_(collinearity),
      group_(problem_.add_group("image")),
      model_of_camera_(collinearity.block().cameras.size(), -1),
      block_of_camera_(collinearity.block().cameras.size(), -1) {}

lsq::BlockId ImageProblem::add_photo(int photo, const ExteriorOrientation& eo, bool free) {
  const lsq::BlockId b =
      problem_.add_block("photo." + collinearity_.block().photos[photo].id, eo_names(), eo);
  if (!free) problem_.set_block_fixed(b);
  return b;
}

lsq::BlockId ImageProblem::add_point(int point, const Eigen::Vector3d& point_m, bool free) {
  const lsq::BlockId b = problem_.add_block("point." + collinearity_.block().points[point].id,
                                            xyz_names(), {point_m.data(), 3});
  if (!free) problem_.set_block_fixed(b);
  return b;
}

lsq::BlockId ImageProblem::camera_block(int camera) {
  if (block_of_camera_[camera] < 0) {
    const std::vector<double>& calibration = collinearity_.camera_calibration(camera);
    block_of_camera_[camera] =
        problem_.add_block("camera." + collinearity_.block().cameras[camera].id,
                           calibration_names(calibration.size()), calibration);
    problem_.set_block_fixed(block_of_camera_[camera]);
    model_of_camera_[camera] = problem_.add_model(collinearity_.camera_model(camera));
  }
  return block_of_camera_[camera];
}

void ImageProblem::add_image(int image, lsq::BlockId photo, lsq::BlockId point) {
  const int camera = collinearity_.camera(image);
  const lsq::BlockId blocks[3] = {photo, point, camera_block(camera)};
  const models::ImageObservationData data{.xy_m = collinearity_.block().images[image].xy_m};
  const Eigen::Vector2d sigma_m = collinearity_.sigma_m(image);
  problem_.add_observation_sigmas(model_of_camera_[camera], blocks, data.to_array(),
                                  {sigma_m.data(), 2}, group_);
}

lsq::SolverSummary ImageProblem::adjust(int max_iterations, double rank_tolerance) {
  lsq::SolverOptions options;
  options.linear_solver = lsq::LinearSolverType::dense;
  options.threads = 1;
  options.max_iterations = max_iterations;
  options.rank_tolerance = rank_tolerance;
  lsq::SolverSummary summary = lsq::Adjustment(problem_, options).solve();
  if (summary.termination == lsq::Termination::no_convergence &&
      summary.final_vtpv <= kExactFitVtpv) {
    summary.termination = lsq::Termination::converged;
    summary.message = "converged: an exact fit at the rounding floor of v^T P v";
  }
  return summary;
}

}  // namespace alidade::models
