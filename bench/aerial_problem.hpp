// The problem both aerial-block benchmarks solve (aerial_block.cpp with
// alidade, ceres_aerial.cpp with Ceres): a block simulated from a spec file
// of `alidade simulate` (io/formats/simulation_spec.hpp, docs/simulation.md), the
// spec's estimates, drifts and adjust settings applied (io::apply_request),
// approximations completed (io::compute_approximations) and the lsq problem
// built (models::build_problem): the steps `alidade adjust` takes before it
// solves (models/pipeline/adjust_block.cpp), without writing and parsing a project file.
// The simulator is deterministic, so the two executables solve the same
// problem from the same start.
//
// Also: the solver options `alidade adjust` derives from the block's adjust
// settings, and the process's peak resident memory.
#pragma once

#include "alidade/io/formats/simulation_spec.hpp"
#include "alidade/lsq/solver.hpp"
#include "alidade/models/photogrammetry/approximations.hpp"
#include "alidade/models/problem_builder.hpp"
#include "alidade/models/simulation/simulator.hpp"

#include <sys/resource.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>

namespace alidade::bench {

struct AerialProblem {
  std::unique_ptr<models::BlockProblem> built;  // stable address for the models it holds
  models::AdjustSettings adjust;                // the block's adjust record
  std::int64_t photos = 0, tie_points = 0, control_points = 0, image_observations = 0;
  double simulate_seconds = 0;  // simulator and approximations
  double build_seconds = 0;     // models::build_problem
};

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Peak resident set size of this process so far (getrusage ru_maxrss), MiB.
inline double peak_memory_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: kibibytes
}

// Page faults of this process so far that needed no I/O (ru_minflt): each
// maps fresh memory, 4 KiB or, for advised buffers, 2 MiB at a time.
inline long minor_page_faults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

// Throws models::InputError for a bad spec or a block that cannot be built.
// The block itself is released once the problem is built.
inline AerialProblem make_aerial_problem(const std::filesystem::path& spec_file) {
  AerialProblem out;
  auto start = std::chrono::steady_clock::now();
  const io::SimulationRequest request = io::read_simulation_spec(spec_file);
  models::SimulatedBlock simulated = models::simulate(request.spec);
  models::Block& block = simulated.block;
  io::apply_request(request, block);
  models::compute_approximations(block);
  out.simulate_seconds = seconds_since(start);
  out.adjust = block.adjust;
  out.photos = static_cast<std::int64_t>(block.photos.size());
  for (const auto& point : block.points) {
    if (point.kind == models::PointKind::tie) ++out.tie_points;
    if (point.kind == models::PointKind::control) ++out.control_points;
  }
  out.image_observations = static_cast<std::int64_t>(block.images.size());
  start = std::chrono::steady_clock::now();
  out.built = std::make_unique<models::BlockProblem>(models::build_problem(block));
  out.build_seconds = seconds_since(start);
  return out;
}

// The solver settings of models/pipeline/adjust_block.cpp: iterations and the cost
// tolerance from the block's adjust record, the rest lsq's defaults.
inline lsq::SolverOptions adjust_solver_options(const models::AdjustSettings& adjust, int threads) {
  lsq::SolverOptions options;
  options.max_iterations = adjust.iterations;
  options.cost_tolerance = adjust.tolerance;
  options.threads = threads;
  return options;
}

}  // namespace alidade::bench
