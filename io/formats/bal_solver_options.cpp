// The solver options of `alidade bal` (see bal_solver_options.hpp).
#include "alidade/io/formats/bal_solver_options.hpp"

namespace alidade::io {

lsq::SolverOptions bal_solver_options() {
  lsq::SolverOptions options;
  options.max_iterations = 50;
  options.function_tolerance = 1e-6;
  options.start_lambda = 1e-4;
  return options;
}

}  // namespace alidade::io
