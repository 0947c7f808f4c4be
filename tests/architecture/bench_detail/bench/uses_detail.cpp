// A fixture for the include-graph test: a benchmark that includes an lsq
// detail header, which include_graph.cmake must reject.
#include "alidade/lsq/detail/blas.hpp"
