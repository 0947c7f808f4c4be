// Units of a named parameter (docs/results.md) on the command line of
// `alidade test` and `alidade compare`.
//
//  - A value given for a parameter is a quantity of the parameter's kind
//    (io/project/quantity.hpp): a number followed by a unit of that kind
//    (`120arcsec`, `153.02mm`, `-0:04:25.57`, `2arcsec/s`), or a plain
//    number in SI units (m, rad, s, m/s, rad/s; camera c, x0, y0 in m).
//    Names without a known kind (and the plain-number kinds) take plain
//    numbers only.
//  - A value is shown in the parameter's natural unit: arc-seconds for
//    angles, arc-seconds per second for angular rates, mm for c, x0 and y0,
//    um for the Ebner coefficients, m, s and m/s for lengths, times and
//    velocities (the display units of io/report/display_units.hpp); the
//    plain-number parameters (datum scale, Brown coefficients) and names
//    without a known kind as they are (SI).
#pragma once

#include "alidade/io/project/source_position.hpp"
#include "alidade/io/report/display_units.hpp"

#include <string_view>

namespace alidade::io {

// The parameter's value written as `text`, in SI units. Throws
// models::InputError at `position` naming the text and the expected kind.
double parse_parameter_value(std::string_view name, std::string_view text,
                             const SourcePosition& position);

DisplayUnit display_unit(std::string_view name);

}  // namespace alidade::io
