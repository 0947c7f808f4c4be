// A map-frame adjustment result in UTM terms (see map_frame_result.hpp).
#include "alidade/models/pipeline/map_frame_result.hpp"

#include "alidade/models/geometry/map_frame_block.hpp"
#include "alidade/models/observations/observation_kind.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <unordered_map>

namespace alidade::models {

namespace {

Eigen::Vector3d transformed_sigma(const Eigen::Matrix3d& j, const Eigen::Vector3d& sigma) {
  return (j.cwiseAbs2() * sigma.cwiseAbs2()).cwiseSqrt();
}

class ParameterIndex {
 public:
  explicit ParameterIndex(std::vector<ParameterResult>& parameters) : parameters_(parameters) {
    for (size_t i = 0; i < parameters.size(); ++i) index_[parameters[i].name] = i;
  }
  // The parameter named `name`, or null.
  ParameterResult* find(const std::string& name) {
    const auto it = index_.find(name);
    return it == index_.end() ? nullptr : &parameters_[it->second];
  }

 private:
  std::vector<ParameterResult>& parameters_;
  std::unordered_map<std::string, size_t> index_;
};

// Replaces three consecutive parameters by `value` and J-transformed sigmas.
void set_xyz(ParameterResult* p, const Eigen::Vector3d& value, const Eigen::Matrix3d& j) {
  const Eigen::Vector3d sigma = transformed_sigma(j, {p[0].sigma, p[1].sigma, p[2].sigma});
  for (int c = 0; c < 3; ++c) {
    p[c].value = value(c);
    p[c].sigma = sigma(c);
    if (p[c].auxiliary && p[c].sigma > 0) p[c].t_value = p[c].value / p[c].sigma;
  }
}

// The auxiliary cofactors of a drift triplet named STEM.x, .y, .z: Q' = J Q J^T.
void convert_drift_cofactors(const Eigen::Matrix3d& j, const std::string& stem,
                             AdjustmentResult& result) {
  const auto& names = result.auxiliary_names;
  std::array<Eigen::Index, 3> at{};
  for (int c = 0; c < 3; ++c) {
    const auto it = std::find(names.begin(), names.end(), stem + "xyz"[c]);
    if (it == names.end()) return;
    at[c] = it - names.begin();
  }
  Eigen::MatrixXd& q = result.auxiliary_cofactors;
  Eigen::MatrixXd rows(3, q.cols());
  for (int c = 0; c < 3; ++c) rows.row(c) = q.row(at[c]);
  rows = j * rows;
  for (int c = 0; c < 3; ++c) q.row(at[c]) = rows.row(c);
  Eigen::MatrixXd cols(q.rows(), 3);
  for (int c = 0; c < 3; ++c) cols.col(c) = q.col(at[c]);
  cols = cols * j.transpose();
  for (int c = 0; c < 3; ++c) q.col(at[c]) = cols.col(c);
}

void convert_parameters(const MapFrame& map, const Block& cartesian, AdjustmentResult& result) {
  ParameterIndex index(result.parameters);
  const Block& utm = result.block;
  for (size_t i = 0; i < utm.photos.size(); ++i) {
    ParameterResult* p = index.find("photo." + utm.photos[i].id + ".X");
    if (p == nullptr || !utm.photos[i].eo) continue;
    const auto& eo = *utm.photos[i].eo;
    const auto& local = *cartesian.photos[i].eo;
    set_xyz(p, {eo[0], eo[1], eo[2]}, map.utm_wrt_local({local[0], local[1], local[2]}));
    for (int c = 3; c < 6; ++c) p[c].value = eo[c];
  }
  for (size_t i = 0; i < utm.points.size(); ++i) {
    ParameterResult* p = index.find("point." + utm.points[i].id + ".X");
    if (p == nullptr || !utm.points[i].approx) continue;
    set_xyz(p, *utm.points[i].approx, map.utm_wrt_local(*cartesian.points[i].approx));
  }
  const Eigen::Matrix3d at_centre = map.utm_wrt_local(Eigen::Vector3d::Zero());
  for (ParameterResult& parameter : result.parameters) {
    const std::string& name = parameter.name;
    const bool drift = name.rfind("gps_drift.", 0) == 0 &&
                       (name.ends_with(".shift.x") || name.ends_with(".velocity.x"));
    if (!drift) continue;
    ParameterResult* p = &parameter;
    set_xyz(p, at_centre * Eigen::Vector3d(p[0].value, p[1].value, p[2].value), at_centre);
    convert_drift_cofactors(at_centre, name.substr(0, name.size() - 1), result);
  }
}

// Signed per-component quantities J v, positive ones as sigmas.
void convert_position_observation(const Eigen::Matrix3d& j, ObservationResult& o) {
  if (o.residual.size() != 3) return;
  const auto signed_xyz = [&](ObservationRows<double>& v) {
    const Eigen::Vector3d u = j * Eigen::Vector3d(v[0], v[1], v[2]);
    v = {u(0), u(1), u(2)};
  };
  const auto sigma_xyz = [&](ObservationRows<double>& v) {
    const Eigen::Vector3d u = transformed_sigma(j, {v[0], v[1], v[2]});
    v = {u(0), u(1), u(2)};
  };
  signed_xyz(o.residual);
  signed_xyz(o.external);
  sigma_xyz(o.sigma);
  sigma_xyz(o.mdb);
}

void convert_observations(const MapFrame& map, const Block& cartesian, AdjustmentResult& result) {
  for (ObservationResult& o : result.observations) {
    const ObservationKindInfo& kind = describe(o.kind);
    if (kind.quantity != ObservedQuantity::position || !kind.frame_position) continue;
    if (const auto p_local = kind.frame_position(cartesian, o.index))
      convert_position_observation(map.utm_wrt_local(*p_local), o);
  }
  std::unordered_map<std::string, size_t> point_index;
  for (size_t i = 0; i < cartesian.points.size(); ++i) point_index[cartesian.points[i].id] = i;
  for (CheckpointResult& checkpoint : result.checkpoints) {
    const Point& point = cartesian.points[point_index.at(checkpoint.point)];
    checkpoint.difference = map.utm_wrt_local(point.given) * checkpoint.difference;
  }
}

}  // namespace

void utm_result_from_cartesian(const MapFrame& map, const Block& utm_block,
                               AdjustmentResult& result) {
  const Block cartesian = std::move(result.block);
  result.block = utm_block;
  result.block.adjust = cartesian.adjust;
  utm_estimates(cartesian, map, result.block);
  result.frame = utm_block.frame;
  convert_parameters(map, cartesian, result);
  convert_observations(map, cartesian, result);
}

}  // namespace alidade::models
