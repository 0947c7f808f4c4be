// The drift rules: a strip's reference time by its t0 mode, a strip without
// photos refused, the block's reference time, the elapsed time per scope,
// the drift set of a photo and the instance IDs of a scope.
#include "alidade/models/drift_reference.hpp"

#include "alidade/models/input_error.hpp"

#include <catch2/catch.hpp>

using namespace alidade::models;

namespace {

// Strips s1 (photos at 10, 14, 12 s) and s2 (photo at 30 s); a photo at 50 s
// in no strip.
Block timed_block() {
  Block block;
  block.strips.resize(2);
  block.strips[0].id = "s1";
  block.strips[1].id = "s2";
  const double times[] = {10, 14, 12, 30, 50};
  const int strips[] = {0, 0, 0, 1, -1};
  for (int p = 0; p < 5; ++p) {
    Photo& photo = block.photos.emplace_back();
    photo.id = std::string("p").append(std::to_string(p));
    photo.t_s = times[p];
    photo.strip = strips[p];
  }
  return block;
}

}  // namespace

TEST_CASE("drift reference: a strip's t0 is its first or mean exposure time, or as given") {
  Block block = timed_block();
  block.strips[0].t0_mode = StripT0::first;
  block.strips[1].t0_mode = StripT0::given;
  block.strips[1].t0_s = 29.5;
  resolve_strip_reference_times(block);
  CHECK(block.strips[0].t0_s == 10);  // earliest, though listed first only by chance
  CHECK(block.strips[1].t0_s == 29.5);
  block.strips[0].t0_mode = StripT0::mean;
  resolve_strip_reference_times(block);
  CHECK(block.strips[0].t0_s == 12);  // (10 + 14 + 12) / 3, exact in binary
}

TEST_CASE("drift reference: a strip without photos is refused at its record") {
  Block block = timed_block();
  block.strips.push_back({.id = "empty", .where = {"block.adj", 7}});
  CHECK_THROWS_WITH(resolve_strip_reference_times(block),
                    "block.adj:7: strip has no photos (got 'empty')");
}

TEST_CASE("drift reference: elapsed time and drift set per scope") {
  Block block = timed_block();
  resolve_strip_reference_times(block);  // mean: s1 12 s, s2 30 s
  const DriftReference drift(block);
  CHECK(drift.block_t0_s() == 23.2);  // (10 + 14 + 12 + 30 + 50) / 5
  const Photo& second = block.photos[1];
  CHECK(drift.elapsed_s(DriftScope::strip, second) == 2);
  CHECK(drift.elapsed_s(DriftScope::block, second) == 14 - 23.2);
  CHECK(drift.elapsed_s(DriftScope::none, second) == 14);  // t0 0: unused drifts meet t
  CHECK(drift.scope_index(DriftScope::strip, block.photos[3], {}) == 1);
  CHECK(drift.scope_index(DriftScope::block, block.photos[3], {}) == 0);
  CHECK_THROWS_AS(drift.scope_index(DriftScope::strip, block.photos[4], {"block.adj", 9}),
                  InputError);
}

TEST_CASE("drift reference: the instance IDs of a scope") {
  Block block = timed_block();
  CHECK(drift_scope_names(block, DriftScope::block, {}) == std::vector<std::string>{"block"});
  CHECK(drift_scope_names(block, DriftScope::none, {}) == std::vector<std::string>{"block"});
  CHECK(drift_scope_names(block, DriftScope::strip, {}) == std::vector<std::string>{"s1", "s2"});
  CHECK_FALSE(drift_scope_lacks_strips(block, DriftScope::strip));
  block.strips.clear();
  CHECK(drift_scope_lacks_strips(block, DriftScope::strip));
  CHECK_FALSE(drift_scope_lacks_strips(block, DriftScope::block));
  CHECK_THROWS_AS(drift_scope_names(block, DriftScope::strip, {"block.adj", 3}), InputError);
}
