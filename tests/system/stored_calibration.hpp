// System-test support: a calibration block adjusted and its result.json
// written once per test process, into a directory of the process's own
// (ctest runs the test cases of one file as processes side by side, and a
// file they shared could be read half-written), for the tests that carry
// that calibration into other blocks.
#pragma once

#include "alidade/io/report/result_json.hpp"
#include "alidade/models/pipeline/adjust_block.hpp"
#include "io/formats/scratch_directory.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <string>

namespace alidade::testing {

// The path of DIRECTORY/calibration.json, the result of adjusting `block`.
inline std::string write_calibration_result(const models::Block& block,
                                            const ScratchDirectory& directory) {
  const models::AdjustmentResult result = models::adjust_block(block, {});
  REQUIRE(result.summary.converged());
  const auto file = directory.path() / "calibration.json";
  std::ofstream out(file);
  io::write_result_json(result, out);
  return file.string();
}

}  // namespace alidade::testing
