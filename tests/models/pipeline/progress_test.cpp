// Tests of models/pipeline/progress: each phase tells its start and its end
// to the callback, in order, with its round, and is recorded with a wall time
// that covers the work it ran (measured here by an independent clock).
#include "alidade/models/pipeline/progress.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <stdexcept>
#include <thread>

using namespace alidade::models;

TEST_CASE("progress: phases are announced, timed and recorded in order") {
  std::vector<ProgressEvent> events;
  std::vector<PhaseTime> record;
  Progress progress([&](const ProgressEvent& e) { events.push_back(e); }, record);
  const auto start = std::chrono::steady_clock::now();
  const int value = progress.phase("approximations", [] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    return 7;
  });
  const std::chrono::duration<double> outside = std::chrono::steady_clock::now() - start;
  progress.start("cofactors", "data snooping round 2");
  progress.finish();

  CHECK(value == 7);
  REQUIRE(events.size() == 4);
  CHECK(events[0].phase == "approximations");
  CHECK_FALSE(events[0].finished);
  CHECK(events[1].finished);
  CHECK(events[3].round == "data snooping round 2");
  REQUIRE(record.size() == 2);
  CHECK(record[0].name == "approximations");
  CHECK(record[1].round == "data snooping round 2");
  // The phase slept 20 ms, and the clock around it saw at least its time.
  CHECK(record[0].seconds >= 0.020);
  CHECK(record[0].seconds <= outside.count());
  CHECK(events[1].seconds == record[0].seconds);
}

TEST_CASE("progress: a phase that throws is still recorded, without a callback") {
  std::vector<PhaseTime> record;
  Progress progress({}, record);
  CHECK_THROWS(
      progress.phase("reading the project", []() -> int { throw std::runtime_error("x"); }));
  REQUIRE(record.size() == 1);
  CHECK(record[0].name == "reading the project");
}
