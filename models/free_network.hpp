// Free networks (`datum free [points=all|ID,...]`, docs/adjustment.md "Free
// networks"): a block of image observations only, in frame local, whose
// normal equations are singular along the 7 directions of a similarity
// transformation of the object space (3 translations, 3 rotations, the
// scale). Every observation is invariant under
//     X' = t + s R X  (points and projection centres),   R_photo' = R R_photo,
// with the camera calibration unchanged.
//
// hold_minimal_datum: the builder holds a minimal datum: all of the first
//     photo (photo A) and, of the photo farthest from it (photo B), the
//     coordinate along which they are farthest apart (the scale);
// datum_directions: the null space G at the current values, in the layout
//     of Problem::all_values(), about the centroid c of the chosen points:
//       translation k:  point and centre rows e_k;
//       rotation k:     point and centre rows e_k x (X - c); attitude rows
//                       d(omega, phi, kappa) = M^-1 e_k, M = [e_x, Rx(omega) e_y,
//                       R(omega, phi, kappa) e_z] (dR R^T = [M d(opk)]x);
//       scale:          point and centre rows X - c;
// move_to_inner_constraint_datum: the estimates of the minimal datum are
//     transformed by the similarity (Eigen::umeyama: least squares, closed
//     form) that best maps the chosen points onto their given coordinates,
//     so that afterwards the best such similarity is the identity: the
//     nonlinear form of the inner constraints G^T W (x - x_given) = 0;
// chosen_components: W, per parameter component.
#pragma once

#include "alidade/models/block.hpp"
#include "alidade/models/problem_builder.hpp"

#include <Eigen/Core>

#include <vector>

namespace alidade::models {

// Throws InputError at the datum record when the block is not a free
// network (GPS, IMU or control observations, another frame than local,
// `fix` or weighted photos and points, fewer than 2 photos), a listed point
// is unknown or not adjusted, or the chosen points are fewer than 3 or on a
// line.
void hold_minimal_datum(const Block& block, BlockProblem& built);

Eigen::MatrixXd datum_directions(const BlockProblem& built);
std::vector<bool> chosen_components(const BlockProblem& built);
void move_to_inner_constraint_datum(BlockProblem& built, const Eigen::VectorXd& given_values);

}  // namespace alidade::models
