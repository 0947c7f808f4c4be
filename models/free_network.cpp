// Minimal datum, null space and similarity of a free network; see free_network.hpp.
#include "alidade/models/free_network.hpp"

#include "alidade/models/geometry/rotation.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

namespace alidade::models {
namespace {

constexpr int kDirections = 7;

void require_free_network(const Block& block) {
  const SourceLocation& where = block.free_network.where;
  if (block.frame.kind != FrameKind::local)
    throw InputError(where,
                     "datum free needs frame local (a similarity of the object space "
                     "leaves every observation unchanged only there)");
  const bool control = std::any_of(block.points.begin(), block.points.end(),
                                   [](const Point& p) { return p.kind == PointKind::control; });
  if (!block.gps.empty() || !block.imu.empty() || control)
    throw InputError(where,
                     "datum free with GPS, IMU or control observations: they define the "
                     "datum (remove the datum record)");
  if (!block.fixes.empty())
    throw InputError(block.fixes.front().where, "fix together with datum free: choose one datum",
                     block.fixes.front().name);
  if (block.photos.size() < 2) throw InputError(where, "datum free needs at least 2 photos");
}

Eigen::Vector3d position(const lsq::Problem& problem, lsq::BlockId b) {
  const auto v = problem.values(b);
  return {v[0], v[1], v[2]};
}

// The inner constraints need G^T W G regular: at least 3 chosen points, not
// on a line (the rotation about that line would be free).
void require_spread(const BlockProblem& built, const SourceLocation& where) {
  const auto& points = built.free_network.points;
  Eigen::Matrix3Xd x(3, points.size());
  for (std::size_t k = 0; k < points.size(); ++k) x.col(k) = position(built.problem, points[k]);
  const Eigen::Matrix3Xd centred = x.colwise() - x.rowwise().mean();
  // Spread below 1e-6 of the largest (a micrometre over a metre) counts as none.
  constexpr double kFlat = 1e-6;
  const Eigen::Vector3d spread = Eigen::JacobiSVD<Eigen::Matrix3Xd>(centred).singularValues();
  if (points.size() < 3 || !(spread[1] > kFlat * spread[0]))
    throw InputError(where,
                     "datum free points=: the inner constraints need at least 3 points "
                     "not on a line");
}

void choose_points(const Block& block, BlockProblem& built) {
  auto& datum = built.free_network;
  datum.all_points = block.free_network.points.empty();
  if (datum.all_points) {
    for (const lsq::BlockId b : built.point)
      if (b >= 0) datum.points.push_back(b);
    return;
  }
  std::unordered_map<std::string, int> index;
  for (std::size_t p = 0; p < block.points.size(); ++p)
    index.emplace(block.points[p].id, static_cast<int>(p));
  for (const std::string& id : block.free_network.points) {
    const auto found = index.find(id);
    if (found == index.end() || built.point[found->second] < 0)
      throw InputError(block.free_network.where,
                       "datum free points=: no point of this ID in the adjustment", id);
    datum.points.push_back(built.point[found->second]);
  }
}

// Photo A (all) and the coordinate of photo B farthest from it along which they differ most.
void hold_photos(BlockProblem& built, const SourceLocation& where) {
  lsq::Problem& problem = built.problem;
  const lsq::BlockId a = built.photo.front();
  lsq::BlockId b = a;
  double farthest = 0;
  for (const lsq::BlockId p : built.photo) {
    const double distance = (position(problem, p) - position(problem, a)).norm();
    if (distance > farthest) farthest = distance, b = p;
  }
  if (b == a) throw InputError(where, "datum free: every photo has the same projection centre");
  int axis = 0;
  (position(problem, b) - position(problem, a)).cwiseAbs().maxCoeff(&axis);
  for (int c = 0; c < 6; ++c) built.free_network.held.emplace_back(a, c);
  built.free_network.held.emplace_back(b, axis);
  for (const auto& [block_id, c] : built.free_network.held)
    problem.set_component_state(block_id, c, lsq::ComponentState::fixed);
}

Eigen::Vector3d centroid(const BlockProblem& built) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const lsq::BlockId b : built.free_network.points) sum += position(built.problem, b);
  return sum / static_cast<double>(built.free_network.points.size());
}

// The rows of one position (3 x 7) about c.
Eigen::Matrix<double, 3, 7> position_rows(const Eigen::Vector3d& x, const Eigen::Vector3d& c) {
  Eigen::Matrix<double, 3, 7> rows;
  const Eigen::Vector3d d = x - c;
  rows.leftCols<3>().setIdentity();
  for (int k = 0; k < 3; ++k) rows.col(3 + k) = Eigen::Vector3d::Unit(k).cross(d);
  rows.col(6) = d;
  return rows;
}

// d(omega, phi, kappa) of the rotations about the frame axes (3 x 7, translation and scale 0).
Eigen::Matrix<double, 3, 7> attitude_rows(const Eigen::Vector3d& opk) {
  Eigen::Matrix3d M;
  M.col(0) = Eigen::Vector3d::UnitX();
  M.col(1) = rotation_x(opk.x()) * Eigen::Vector3d::UnitY();
  M.col(2) = rotation_opk(opk) * Eigen::Vector3d::UnitZ();
  Eigen::Matrix<double, 3, 7> rows = Eigen::Matrix<double, 3, 7>::Zero();
  rows.middleCols<3>(3) = M.inverse();
  return rows;
}

}  // namespace

void hold_minimal_datum(const Block& block, BlockProblem& built) {
  require_free_network(block);
  for (const lsq::BlockId p : built.photo)
    for (int c = 0; c < 6; ++c)
      if (built.problem.state(p, c) != lsq::ComponentState::free)
        throw InputError(block.free_network.where,
                         "datum free together with a weighted photo: choose one datum",
                         built.problem.component_name(p, c));
  for (const lsq::BlockId p : built.point)
    for (int c = 0; p >= 0 && c < 3; ++c)
      if (built.problem.state(p, c) != lsq::ComponentState::free)
        throw InputError(block.free_network.where,
                         "datum free together with a weighted point: choose one datum",
                         built.problem.component_name(p, c));
  choose_points(block, built);
  require_spread(built, block.free_network.where);
  built.free_network.directions = kDirections;
  hold_photos(built, block.free_network.where);
}

Eigen::MatrixXd datum_directions(const BlockProblem& built) {
  const lsq::Problem& problem = built.problem;
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(problem.parameter_count(), kDirections);
  const Eigen::Vector3d c = centroid(built);
  for (const lsq::BlockId b : built.point)
    if (b >= 0) G.middleRows<3>(problem.offset(b)) = position_rows(position(problem, b), c);
  for (const lsq::BlockId b : built.photo) {
    const auto v = problem.values(b);
    G.middleRows<3>(problem.offset(b)) = position_rows(position(problem, b), c);
    G.middleRows<3>(problem.offset(b) + 3) = attitude_rows({v[3], v[4], v[5]});
  }
  return G;
}

std::vector<bool> chosen_components(const BlockProblem& built) {
  std::vector<bool> chosen(static_cast<std::size_t>(built.problem.parameter_count()), false);
  for (const lsq::BlockId b : built.free_network.points)
    for (int c = 0; c < 3; ++c)
      chosen[static_cast<std::size_t>(built.problem.offset(b) + c)] = true;
  return chosen;
}

void move_to_inner_constraint_datum(BlockProblem& built, const Eigen::VectorXd& given_values) {
  lsq::Problem& problem = built.problem;
  const auto& points = built.free_network.points;
  Eigen::Matrix3Xd from(3, points.size()), to(3, points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    from.col(k) = position(problem, points[k]);
    to.col(k) = given_values.segment<3>(problem.offset(points[k]));
  }
  const Eigen::Matrix4d T = Eigen::umeyama(from, to, true);
  const Eigen::Matrix3d sR = T.topLeftCorner<3, 3>();
  const Eigen::Matrix3d R = sR / std::cbrt(sR.determinant());
  const auto move = [&](lsq::BlockId b) {
    const Eigen::Vector3d x = sR * position(problem, b) + T.topRightCorner<3, 1>();
    for (int c = 0; c < 3; ++c) problem.values(b)[c] = x[c];
  };
  for (const lsq::BlockId b : built.point)
    if (b >= 0) move(b);
  for (const lsq::BlockId b : built.photo) {
    move(b);
    const auto v = problem.values(b);
    const Eigen::Vector3d opk = opk_from_rotation(R * rotation_opk({v[3], v[4], v[5]}));
    // The angle nearest the adjusted one (opk_from_rotation returns omega
    // and kappa in (-pi, pi]).
    for (int c = 0; c < 3; ++c)
      v[3 + c] =
          opk[c] + 2 * std::numbers::pi * std::round((v[3 + c] - opk[c]) / (2 * std::numbers::pi));
  }
}

}  // namespace alidade::models
