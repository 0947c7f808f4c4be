// The components of a parameter name (docs/results.md) and the kind of
// quantity of each, so that `estimate ... sigma.NAME=VALUE` can be read in the
// right units. The problem builder, not the parser, decides whether the
// named parameter exists.
//
// A full name (`mount.m1.lever.x`) has one component with an empty suffix; a
// name that stops at a group (`mount.m1.lever`, `point.p7`, `photo.1001`) has
// one component per member, whose suffix completes the name
// (`mount.m1.lever` + `.x`). Identifiers may hold dots, so a name is matched
// by its first segment and its ending; a camera is named per parameter only
// (`camera.ID.c`), since its members depend on its calibration model.
#pragma once

#include "alidade/io/project/quantity.hpp"

#include <span>
#include <string_view>

namespace alidade::io {

struct ParameterComponent {
  std::string_view suffix;  // "" or ".x", ".omega", ...
  Kind kind;
};

// Empty when the name has none of the forms of docs/results.md.
std::span<const ParameterComponent> parameter_components(std::string_view name);

}  // namespace alidade::io
