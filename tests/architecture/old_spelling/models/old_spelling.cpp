// A fixture for the include-graph test: a library header included without
// its alidade/ prefix, which include_graph.cmake must reject.
#include "lsq/problem.hpp"
