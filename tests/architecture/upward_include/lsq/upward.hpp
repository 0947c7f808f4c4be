// A fixture for the include-graph test: an lsq header that includes models,
// which include_graph.cmake must reject.
#pragma once

#include "alidade/models/block.hpp"
