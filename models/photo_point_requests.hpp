// `estimate` and `fix` requests that name photos and points
// (docs/project-format.md, "Datum"), applied to a built problem:
//
//   fix photo.ID | photo.ID.C | point.ID | point.ID.C
//       the component(s) held at their given values;
//   estimate photo.ID... sigma.photo.ID=...  (or point.ID, or one component)
//       the component(s) weighted around their given values with that sigma
//       (the pseudo-observation x = x_given, counted as an observation);
//       without sigma.NAME= the request changes nothing (photos and points
//       are free).
//
// The given value of a photo is its exterior orientation when the problem is
// built (Photo::eo: the photo record's eo=, else its approximation); that of
// a point its coordinates (a control point's given coordinates where it has
// them, else Point::approx: the `point` record's X Y Z, else its
// approximation). Names are matched by the block name (photo.ID, point.ID)
// and an optional component suffix, so identifiers may hold dots. Throws
// InputError at the request for an unknown photo or point (or one outside
// the adjustment), an unknown component, a component fixed twice, and one
// both fixed and estimated.
#pragma once

#include "alidade/models/block.hpp"
#include "alidade/models/problem_builder.hpp"

#include <string_view>

namespace alidade::models {

// Whether `name` is handled here (it starts with photo. or point.).
bool names_photo_or_point(std::string_view name);

void apply_photo_point_requests(const Block& block, BlockProblem& built);

}  // namespace alidade::models
