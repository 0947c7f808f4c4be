// A fixture for the include-graph test: a public lsq header that includes a
// detail header (so every includer of this header would reach it), which
// include_graph.cmake must reject.
#pragma once

#include "alidade/lsq/detail/normal_equations.hpp"
