// Timed phases; see progress.hpp.
#include "alidade/models/pipeline/progress.hpp"

namespace alidade::models {

void Progress::start(const std::string& phase, const std::string& round) {
  current_ = phase;
  round_ = round;
  started_ = std::chrono::steady_clock::now();
  if (callback_) callback_({current_, round_, false, 0});
}

double Progress::finish() {
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - started_;
  record_.push_back({current_, round_, elapsed.count()});
  if (callback_) callback_({current_, round_, true, elapsed.count()});
  return elapsed.count();
}

}  // namespace alidade::models
