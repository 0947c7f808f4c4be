// A fixture for the include-graph test: a file helper of io/files that
// includes lsq (io/files may include only base), which include_graph.cmake
// must reject.
#include "alidade/lsq/problem.hpp"
