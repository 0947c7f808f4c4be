// `alidade simulate SPEC --out DIR`: reads the spec file (key = value lines,
// io/formats/simulation_spec.hpp, keys listed at the end of docs/simulation.md),
// simulates the block (models/simulation/simulator.hpp) and writes DIR/project.adj
// (io/project/project_writer.hpp; `alidade adjust DIR/project.adj` adjusts it) and
// DIR/truth.json (io/formats/truth_json.hpp), atomically; DIR is created only when
// the spec is valid. Exit status 0 when written, 1 for a bad spec
// (`file:line: ...` on stderr, nothing written).
#pragma once

#include "alidade/cli/command.hpp"

namespace alidade::cli {

void add_simulate_command(CLI::App& app, Action& action);

}  // namespace alidade::cli
