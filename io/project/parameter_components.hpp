// The components of a parameter name (docs/results.md) and the kind of
// quantity of each, so that `estimate ... sigma.NAME=VALUE` can be read in the
// right units. The names and their quantities are those of the parameter
// catalogue (models/parameters/parameter_catalogue.hpp); the problem
// builder, not the parser, decides whether the named parameter exists.
//
// A full name (`mount.m1.lever.x`) has one component with an empty suffix; a
// name that stops at a group (`mount.m1.lever`, `datum.shift`, `point.p7`,
// `photo.1001`) has one component per member, whose suffix completes the
// name (`mount.m1.lever` + `.x`). A camera is named per parameter only
// (`camera.ID.c`), since its members depend on its calibration model.
#pragma once

#include "alidade/io/project/quantity.hpp"
#include "alidade/models/parameters/quantity.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace alidade::io {

struct ParameterComponent {
  std::string suffix;  // "" or ".x", ".omega", ...
  Kind kind;
};

// The project format's kind of quantity (the units it is written in) of a
// catalogue quantity.
Kind input_kind(models::Quantity quantity);

// Empty when the name has none of the forms of docs/results.md.
std::vector<ParameterComponent> parameter_components(std::string_view name);

}  // namespace alidade::io
