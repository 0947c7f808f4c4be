// Progress of a long computation as timed phases: each phase reports its start
// and its end with its wall-clock time to a callback (e.g. a line on stderr,
// cli/progress_printer.hpp), and is recorded as a PhaseTime
// (models/pipeline/run_record.hpp). No global state: the callback is passed
// down with the options of the computation.
#pragma once

#include "alidade/models/pipeline/run_record.hpp"

#include <chrono>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace alidade::models {

struct ProgressEvent {
  std::string phase;
  std::string round;      // the solve a step belongs to (PhaseTime::round)
  bool finished = false;  // false: the phase starts
  double seconds = 0;     // wall time of the phase when finished
};

using ProgressCallback = std::function<void(const ProgressEvent&)>;

// Times phases, tells `callback` (may be empty) and appends each finished
// phase to `record`, which must outlive this object.
class Progress {
 public:
  Progress(ProgressCallback callback, std::vector<PhaseTime>& record)
      : callback_(std::move(callback)), record_(record) {}

  void start(const std::string& phase, const std::string& round = "");
  // Ends the phase started last (phases do not nest) and returns its seconds.
  double finish();

  // Runs `work` as phase `name` and returns what it returns.
  template <class Work>
  auto phase(const std::string& name, Work&& work) {
    start(name);
    struct Finish {
      Progress& progress;
      ~Finish() { progress.finish(); }
    } finish{*this};
    return work();
  }

 private:
  ProgressCallback callback_;
  std::vector<PhaseTime>& record_;
  std::string current_, round_;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace alidade::models
