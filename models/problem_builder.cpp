// Block -> lsq::Problem; see problem_builder.hpp.
#include "alidade/models/problem_builder.hpp"

#include "alidade/models/drift_reference.hpp"
#include "alidade/models/free_network.hpp"
#include "alidade/models/observations/calibration_prior.hpp"
#include "alidade/models/observations/control_observation.hpp"
#include "alidade/models/observations/gps_observation.hpp"
#include "alidade/models/observations/image_observation.hpp"
#include "alidade/models/observations/imu_observation.hpp"
#include "alidade/models/parameters/parameter_catalogue.hpp"
#include "alidade/models/photo_point_requests.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <map>
#include <memory>
#include <numeric>
#include <span>

namespace alidade::models {
namespace {

using Family = ParameterFamilyId;

const ParameterFamily& family(Family id) {
  return parameter_family(id);
}

double or_default(double value, double fallback) {
  return value < 0 ? fallback : value;
}

// A priori covariance of the observed components of a three-component
// record: its own full covariance (cov=, every component observed), else the
// diagonal of its sigmas, each negative one replaced by the group default.
Eigen::MatrixXd a_priori_covariance(const std::optional<Eigen::Matrix3d>& full,
                                    const Eigen::Vector3d& sigma,
                                    const Eigen::Vector3d& default_sigma,
                                    const std::array<bool, 3>& observed) {
  if (full) return *full;
  Eigen::VectorXd variances(std::count(observed.begin(), observed.end(), true));
  Eigen::Index k = 0;
  for (int c = 0; c < 3; ++c)
    if (observed[c]) {
      const double s = or_default(sigma[c], default_sigma[c]);
      variances[k++] = s * s;
    }
  return variances.asDiagonal();
}

class Builder {
 public:
  explicit Builder(const Block& block) : block_(block), drift_(block) {}

  BlockProblem build() {
    add_auxiliary_blocks();
    apply_estimate_requests();
    add_photos_and_points();
    apply_photo_point_requests(block_, out_);
    if (block_.free_network.free) hold_minimal_datum(block_, out_);
    add_groups();
    reserve_observations();
    add_image_observations();
    add_gps_observations();
    add_imu_observations();
    add_control_observations();
    add_calibration_prior();
    return std::move(out_);
  }

 private:
  lsq::BlockId add_block(std::string name, const ParameterFamily& family,
                         std::span<const double> values, bool reported, bool eliminate = false) {
    const auto id =
        out_.problem.add_block(std::move(name), family.component_names(), values, eliminate);
    out_.reported.push_back(reported);
    return id;
  }

  lsq::BlockId add_fixed(const std::string& name, const ParameterFamily& family,
                         std::span<const double> values, bool reported) {
    const auto id = add_block(name, family, values, reported);
    out_.problem.set_block_fixed(id);
    if (reported) {
      auxiliary_.push_back(id);
      out_.problem.set_joint_cofactors(id);
    }
    return id;
  }

  // The auxiliary blocks of the catalogue (parameter_catalogue.hpp): per
  // owner, instance by instance, its families' blocks; held fixed but for
  // the components their start frees.
  void add_auxiliary_blocks() {
    const auto catalogue = parameter_catalogue();
    out_.family_blocks.assign(catalogue.size(), {});
    for (std::size_t first = 0; first < catalogue.size();) {
      std::size_t last = first;
      while (last < catalogue.size() && catalogue[last].owner == catalogue[first].owner) ++last;
      if (catalogue[first].auxiliary()) add_owner_blocks(catalogue.subspan(first, last - first));
      first = last;
    }
    for (std::size_t k = 0; k < block_.cameras.size(); ++k) {
      const lsq::BlockId brown = blocks_of(Family::camera_brown)[k];
      out_.camera.push_back(brown >= 0 ? brown : blocks_of(Family::camera_ebner)[k]);
    }
    out_.lever = blocks_of(Family::mount_lever);
    out_.boresight = blocks_of(Family::mount_boresight);
    out_.sync = blocks_of(Family::mount_sync);
    out_.gps_shift = blocks_of(Family::gps_drift_shift);
    out_.gps_velocity = blocks_of(Family::gps_drift_velocity);
    out_.imu_offset = blocks_of(Family::imu_drift_offset);
    out_.imu_rate = blocks_of(Family::imu_drift_rate);
    out_.datum = blocks_of(Family::datum).front();
  }

  void add_owner_blocks(std::span<const ParameterFamily> families) {
    const std::vector<std::string> instances = families.front().instances(block_);
    for (std::size_t k = 0; k < instances.size(); ++k)
      for (const ParameterFamily& f : families) {
        auto& blocks = out_.family_blocks[static_cast<std::size_t>(f.id)];
        blocks.resize(instances.size(), -1);
        const std::optional<ParameterStart> start = f.start(block_, static_cast<int>(k));
        if (!start) continue;
        const lsq::BlockId b =
            add_fixed(f.block_name(instances[k]), f, start->values, f.reported(block_));
        for (int c = 0; c < f.size(); ++c)
          if (start->free[static_cast<std::size_t>(c)])
            out_.problem.set_component_state(b, c, lsq::ComponentState::free);
        blocks[k] = b;
      }
  }

  const std::vector<lsq::BlockId>& blocks_of(Family id) const {
    return out_.family_blocks[static_cast<std::size_t>(id)];
  }

  void apply_estimate_requests() {
    auto& problem = out_.problem;
    for (const auto& request : block_.estimates) {
      if (names_photo_or_point(request.name)) continue;  // photo_point_requests.hpp
      bool matched = false;
      for (lsq::BlockId b : auxiliary_)
        for (int c = 0; c < problem.block_size(b); ++c) {
          const std::string full = problem.component_name(b, c);
          if (full != request.name && full.rfind(request.name + ".", 0) != 0) continue;
          matched = true;
          if (request.sigma)
            problem.set_component_prior(b, c, problem.values(b)[c], *request.sigma);
          else
            problem.set_component_state(b, c, lsq::ComponentState::free);
        }
      if (!matched)
        throw InputError(request.where, "no parameter of this name (docs/results.md)",
                         request.name);
    }
  }

  void add_photos_and_points() {
    const auto photos = static_cast<std::int64_t>(block_.photos.size());
    const auto points = static_cast<std::int64_t>(block_.points.size());
    out_.problem.reserve_blocks(photos + points, 6 * photos + 3 * points);
    out_.reported.reserve(out_.reported.size() + block_.photos.size() + block_.points.size());
    out_.photo.reserve(block_.photos.size());
    out_.point.reserve(block_.points.size());
    for (const auto& photo : block_.photos) {
      if (!photo.eo)
        throw InputError(photo.where, "photo has no approximate exterior orientation", photo.id);
      const auto& eo = *photo.eo;
      const ParameterFamily& photos = family(Family::photo);
      out_.photo.push_back(add_block(photos.block_name(photo.id), photos, eo, true));
    }
    std::vector<int> image_count(block_.points.size(), 0);
    for (const auto& image : block_.images) ++image_count[image.point];
    for (size_t p = 0; p < block_.points.size(); ++p) {
      const auto& point = block_.points[p];
      const bool in_adjustment = point.kind != PointKind::check &&
                                 (image_count[p] > 0 || point.kind == PointKind::control);
      if (!in_adjustment) {
        out_.point.push_back(-1);
        continue;
      }
      Eigen::Vector3d start = point.approx ? *point.approx : point.given;
      if (!point.approx && point.kind == PointKind::tie)
        throw InputError(point.where, "tie point has no approximate coordinates", point.id);
      if (point.kind == PointKind::control && !point.approx)
        for (int c = 0; c < 3; ++c)
          if (!point.observed[c])
            throw InputError(point.where,
                             "control point has no approximation for its unobserved coordinates",
                             point.id);
      const std::array<double, 3> values{start.x(), start.y(), start.z()};
      const ParameterFamily& points = family(Family::point);
      const auto id =
          add_block(points.block_name(point.id), points, values, true, /*eliminate=*/true);
      out_.point.push_back(id);
      if (point.kind == PointKind::control)
        for (int c = 0; c < 3; ++c)
          if (point.observed[c] && point.sigma_m[c] == 0) {
            out_.problem.values(id)[c] = point.given[c];
            out_.problem.set_component_state(id, c, lsq::ComponentState::fixed);
          }
    }
  }

  void add_groups() {
    const auto group_of = [](ObservationKind kind) { return std::string(describe(kind).group); };
    for (const auto& camera : block_.cameras)
      out_.image_group.push_back(
          out_.problem.add_group(group_of(ObservationKind::image) + "." + camera.id));
    out_.gps_group = out_.problem.add_group(group_of(ObservationKind::gps));
    out_.imu_group = out_.problem.add_group(group_of(ObservationKind::imu));
    out_.control_group = out_.problem.add_group(group_of(ObservationKind::control));
  }

  // Room for every observation build() adds (image, GPS, IMU, control: at
  // most 3 components each), so that filling the problem moves no storage.
  void reserve_observations() {
    std::int64_t images = 0;
    for (const auto& image : block_.images) images += out_.point[image.point] >= 0;
    std::int64_t controls = 0;
    for (const auto& point : block_.points) controls += point.kind == PointKind::control;
    const auto gps = static_cast<std::int64_t>(block_.gps.size());
    const auto imu = static_cast<std::int64_t>(block_.imu.size());
    const std::int64_t count = images + gps + imu + controls;
    out_.problem.reserve_observations(
        count, 3 * images + 6 * gps + 4 * imu + controls,
        ImageObservationData::kSize * images + GpsObservationData::kSize * gps +
            ImuObservationData::kSize * imu + ControlObservationData::kSize * controls,
        4 * images + 9 * (gps + imu + controls));
    out_.source.reserve(static_cast<std::size_t>(count) + 1);  // + the calibration prior
  }

  void record(ObservationKind kind, int index) { out_.source.push_back({kind, index}); }

  void add_image_observations() {
    auto& problem = out_.problem;
    std::vector<lsq::ModelId> model_of_camera;
    for (const auto& camera : block_.cameras) {
      std::shared_ptr<const lsq::ObservationModel> model;
      if (camera.calibration == CalibrationModel::brown)
        model = std::make_shared<ImageObservationModel<BrownCalibration>>(block_.frame,
                                                                          BrownCalibration{});
      else
        model = std::make_shared<ImageObservationModel<EbnerCalibration>>(
            block_.frame, EbnerCalibration{camera.ebner_base});
      model_of_camera.push_back(problem.add_model(model));
    }
    out_.image_observation.assign(block_.images.size(), -1);
    for (size_t i = 0; i < block_.images.size(); ++i) {
      const auto& image = block_.images[i];
      const lsq::BlockId point = out_.point[image.point];
      if (point < 0) continue;  // check point: intersected after the adjustment
      const int camera = block_.mounts[block_.photos[image.photo].mount].camera;
      const lsq::BlockId blocks[3] = {out_.photo[image.photo], point, out_.camera[camera]};
      const ImageObservationData data{.xy_m = image.xy_m};
      const double sigmas[2] = {or_default(image.sigma_m.x(), block_.sigmas.image_m.x()),
                                or_default(image.sigma_m.y(), block_.sigmas.image_m.y())};
      out_.image_observation[i] = problem.add_observation_sigmas(
          model_of_camera[camera], blocks, data.to_array(), sigmas, out_.image_group[camera]);
      record(ObservationKind::image, static_cast<int>(i));
    }
  }

  // Antenna velocity for the synchronisation term (gps_observation.hpp).
  Eigen::Vector3d velocity(int photo) const {
    return antenna_velocity_m_s(block_, photo, gps_of_photo_, photos_of_strip_);
  }

  // The photo's antenna position where its GPS observes it, else (per
  // component) the approximate projection centre: the reference position of
  // the utm lever-arm scale (gps_observation.hpp) and of the IMU attitude
  // axes (imu_observation.hpp), constants of an observation that change
  // negligibly over the metres between the two.
  Eigen::Vector3d reference_position(int photo) const {
    const auto& eo = *block_.photos[photo].eo;
    Eigen::Vector3d p(eo[0], eo[1], eo[2]);
    if (gps_of_photo_[photo] < 0) return p;
    const auto& gps = block_.gps[gps_of_photo_[photo]];
    for (int c = 0; c < 3; ++c)
      if (gps.observed[c]) p[c] = gps.position_m[c];
    return p;
  }

  void add_gps_observations() {
    auto& problem = out_.problem;
    gps_of_photo_.assign(block_.photos.size(), -1);
    for (size_t g = 0; g < block_.gps.size(); ++g)
      gps_of_photo_[block_.gps[g].photo] = static_cast<int>(g);
    photos_of_strip_.assign(block_.strips.size(), {});
    for (size_t p = 0; p < block_.photos.size(); ++p)
      if (block_.photos[p].strip >= 0)
        photos_of_strip_[block_.photos[p].strip].push_back(static_cast<int>(p));
    for (auto& list : photos_of_strip_)
      std::sort(list.begin(), list.end(),
                [&](int a, int b) { return block_.photos[a].t_s < block_.photos[b].t_s; });

    std::map<std::array<bool, 3>, lsq::ModelId> model_of_mask;
    const auto scope = block_.gps_drift.scope;
    out_.gps_observation.assign(block_.gps.size(), -1);
    for (size_t g = 0; g < block_.gps.size(); ++g) {
      const auto& obs = block_.gps[g];
      const auto& photo = block_.photos[obs.photo];
      auto found = model_of_mask.find(obs.observed);
      if (found == model_of_mask.end())
        found =
            model_of_mask
                .emplace(obs.observed,
                         problem.add_model(make_gps_observation_model(block_.frame, obs.observed)))
                .first;
      const int s = drift_.scope_index(scope, photo, obs.where);
      const lsq::BlockId blocks[6] = {out_.photo[obs.photo],
                                      out_.lever[photo.mount],
                                      out_.gps_shift[s],
                                      out_.gps_velocity[s],
                                      out_.datum,
                                      out_.sync[photo.mount]};
      const GpsObservationData data{.antenna_m = reference_position(obs.photo),
                                    .elapsed_s = drift_.elapsed_s(scope, photo),
                                    .velocity_m_s = velocity(obs.photo)};
      out_.gps_observation[g] = problem.add_observation(
          found->second, blocks, data.to_array(),
          a_priori_covariance(obs.covariance_m2, obs.sigma_m, block_.sigmas.gps_m, obs.observed),
          out_.gps_group);
      record(ObservationKind::gps, static_cast<int>(g));
    }
  }

  void add_imu_observations() {
    auto& problem = out_.problem;
    std::map<std::array<bool, 3>, lsq::ModelId> model_of_mask;
    const auto scope = block_.imu_drift.scope;
    out_.imu_observation.assign(block_.imu.size(), -1);
    for (size_t k = 0; k < block_.imu.size(); ++k) {
      const auto& obs = block_.imu[k];
      const auto& photo = block_.photos[obs.photo];
      auto found = model_of_mask.find(obs.observed);
      if (found == model_of_mask.end())
        found = model_of_mask
                    .emplace(obs.observed, problem.add_model(std::make_shared<ImuObservationModel>(
                                               block_.frame, obs.observed)))
                    .first;
      const int s = drift_.scope_index(scope, photo, obs.where);
      const lsq::BlockId blocks[4] = {out_.photo[obs.photo], out_.boresight[photo.mount],
                                      out_.imu_offset[s], out_.imu_rate[s]};
      const ImuObservationData data{.rph_rad = obs.rph_rad,
                                    .elapsed_s = drift_.elapsed_s(scope, photo),
                                    .reference_m = reference_position(obs.photo)};
      out_.imu_observation[k] =
          problem.add_observation(found->second, blocks, data.to_array(),
                                  a_priori_covariance(obs.covariance_rad2, obs.sigma_rad,
                                                      block_.sigmas.imu_rad, obs.observed),
                                  out_.imu_group);
      record(ObservationKind::imu, static_cast<int>(k));
    }
  }

  void add_control_observations() {
    auto& problem = out_.problem;
    std::map<std::array<bool, 3>, lsq::ModelId> model_of_mask;
    out_.control_observation.assign(block_.points.size(), -1);
    for (size_t p = 0; p < block_.points.size(); ++p) {
      const auto& point = block_.points[p];
      if (point.kind != PointKind::control || out_.point[p] < 0) continue;
      std::array<bool, 3> observed{};
      for (int c = 0; c < 3; ++c) observed[c] = point.observed[c] && point.sigma_m[c] != 0;
      if (observed == std::array{false, false, false}) continue;  // every coordinate held fixed
      auto found = model_of_mask.find(observed);
      if (found == model_of_mask.end())
        found = model_of_mask
                    .emplace(observed,
                             problem.add_model(std::make_shared<ControlObservationModel>(observed)))
                    .first;
      const lsq::BlockId blocks[1] = {out_.point[p]};
      const ControlObservationData data{.given_m = point.given};
      out_.control_observation[p] =
          problem.add_observation(found->second, blocks, data.to_array(),
                                  a_priori_covariance(point.covariance_m2, point.sigma_m,
                                                      block_.sigmas.control_m, observed),
                                  out_.control_group);
      record(ObservationKind::control, static_cast<int>(p));
    }
  }

  // The carried auxiliary component of each result.json name.
  std::map<std::string, std::pair<lsq::BlockId, int>> carried_components() const {
    std::map<std::string, std::pair<lsq::BlockId, int>> by_name;
    for (const auto* list : {&out_.camera, &out_.lever, &out_.boresight, &out_.sync})
      for (const lsq::BlockId b : *list)
        for (int c = 0; c < out_.problem.block_size(b); ++c)
          by_name[out_.problem.component_name(b, c)] = {b, c};
    return by_name;
  }

  // Every `fix` name that is no photo or point must name a parameter the
  // weighted calibration carries.
  void check_auxiliary_fixes() const {
    const CalibrationCarryOver* carried =
        block_.calibration && block_.calibration->weighted ? &*block_.calibration : nullptr;
    for (const FixRequest& fix : block_.fixes) {
      if (names_photo_or_point(fix.name)) continue;
      const bool found = carried && std::any_of(carried->names.begin(), carried->names.end(),
                                                [&](const std::string& name) {
                                                  return fix_names_parameter(fix.name, name);
                                                });
      if (!found)
        throw InputError(fix.where,
                         "fix takes photos, points and the parameters a `calibration ... "
                         "weighted` record carries",
                         fix.name);
    }
  }

  // The carried covariance of the kept components; an InputError naming the
  // file when it is not positive definite (judged on the correlation matrix,
  // which is free of the parameters' units).
  Eigen::MatrixXd prior_covariance(const std::vector<int>& kept) const {
    const CalibrationCarryOver& carried = *block_.calibration;
    const auto m = static_cast<Eigen::Index>(kept.size());
    Eigen::MatrixXd covariance(m, m);
    for (Eigen::Index r = 0; r < m; ++r)
      for (Eigen::Index s = 0; s < m; ++s) covariance(r, s) = carried.covariance(kept[r], kept[s]);
    const Eigen::VectorXd scale = covariance.diagonal().cwiseSqrt().cwiseInverse();
    const Eigen::MatrixXd correlation = scale.asDiagonal() * covariance * scale.asDiagonal();
    if (!correlation.allFinite() || correlation.llt().info() != Eigen::Success)
      throw InputError(carried.where,
                       "calibration ... weighted: the covariance " + carried.file +
                           " holds of the carried parameters is not positive definite");
    return covariance;
  }

  // The calibration prior (calibration_prior.hpp): one observation over the
  // carried blocks, in its own group.
  void add_calibration_prior() {
    check_auxiliary_fixes();
    const std::vector<int> kept = calibration_prior_components(block_);
    if (kept.empty()) return;
    const CalibrationCarryOver& carried = *block_.calibration;
    const auto by_name = carried_components();
    auto& problem = out_.problem;
    std::vector<lsq::BlockId> blocks;
    std::vector<int> sizes;
    std::vector<CalibrationPriorRow> rows;
    std::vector<double> data;
    for (const int i : kept) {
      const std::string& name = carried.names[static_cast<std::size_t>(i)];
      const auto [b, c] = by_name.at(name);
      if (problem.state(b, c) != lsq::ComponentState::fixed)
        throw InputError(carried.where,
                         "calibration ... weighted carries this parameter with its covariance; "
                         "an `estimate` request names it too (drop one of them)",
                         name);
      problem.set_component_state(b, c, lsq::ComponentState::free);
      auto at = std::find(blocks.begin(), blocks.end(), b);
      if (at == blocks.end()) {
        blocks.push_back(b);
        sizes.push_back(problem.block_size(b));
        at = blocks.end() - 1;
      }
      rows.push_back({static_cast<int>(at - blocks.begin()), c});
      data.push_back(carried.values(i));
    }
    if (blocks.size() > static_cast<std::size_t>(lsq::kMaxObservationBlocks))
      throw InputError(carried.where, "calibration ... weighted: the prior touches more than " +
                                          std::to_string(lsq::kMaxObservationBlocks) +
                                          " parameter blocks (carry fewer cameras or mounts)");
    const Eigen::MatrixXd covariance = prior_covariance(kept);
    out_.calibration_group = problem.add_group(describe(ObservationKind::calibration).group);
    const lsq::ModelId model =
        problem.add_model(std::make_shared<CalibrationPriorModel>(sizes, std::move(rows)));
    out_.calibration_observation =
        problem.add_observation(model, blocks, data, covariance, out_.calibration_group);
    record(ObservationKind::calibration, 0);
  }

  const Block& block_;
  const DriftReference drift_;
  BlockProblem out_;
  std::vector<lsq::BlockId> auxiliary_;
  std::vector<int> gps_of_photo_;
  std::vector<std::vector<int>> photos_of_strip_;
};

}  // namespace

BlockProblem build_problem(const Block& block) {
  return Builder(block).build();
}

void store_estimates(const BlockProblem& built, Block& block) {
  const auto& problem = built.problem;
  for (size_t p = 0; p < block.photos.size(); ++p) {
    const auto v = problem.values(built.photo[p]);
    block.photos[p].eo = std::array<double, 6>{v[0], v[1], v[2], v[3], v[4], v[5]};
  }
  for (size_t p = 0; p < block.points.size(); ++p) {
    if (built.point[p] < 0) continue;
    const auto v = problem.values(built.point[p]);
    block.points[p].approx = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  for (const ParameterFamily& family : parameter_catalogue()) {
    if (!family.store) continue;
    const auto& blocks = built.family_blocks[static_cast<std::size_t>(family.id)];
    for (std::size_t k = 0; k < blocks.size(); ++k)
      if (blocks[k] >= 0) family.store(block, static_cast<int>(k), problem.values(blocks[k]));
  }
}

}  // namespace alidade::models
