// The exposure events reader (io/formats/events_file.hpp): a file written by
// hand, the UTC leap-second conversion, and malformed files naming their line.
#include "alidade/io/formats/events_file.hpp"

#include <catch2/catch.hpp>

using namespace alidade;

namespace {

std::string error_of(const std::string& text) {
  try {
    io::parse_events(text, "events.txt");
  } catch (const models::InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("events: photo and GPS time per line", "[trajectory][events]") {
  const auto events = io::parse_events(
      "# camera log\ntime_system gps\n1001 381200.5213\n\n1002 381203.0107 # late\n", "e.txt");
  REQUIRE(events.size() == 2);
  CHECK(events[0].photo == "1001");
  CHECK(events[0].t_gps_s == 381200.5213);
  CHECK(events[1].line == 5);
}

TEST_CASE("events: UTC times become GPS times by the leap seconds", "[trajectory][events]") {
  const auto events = io::parse_events("time_system utc leap_seconds=18\np1 100.25\n", "e.txt");
  CHECK(events[0].t_gps_s == 118.25);
}

TEST_CASE("events: malformed files name the line", "[trajectory][events]") {
  CHECK_THAT(error_of("1001 381200.5\n"),
             Catch::Contains("events.txt:1:") && Catch::Contains("time_system"));
  CHECK_THAT(error_of("time_system tai\n"), Catch::Contains("unknown time system"));
  CHECK_THAT(error_of("time_system gps\n1001\n"),
             Catch::Contains("events.txt:2:") && Catch::Contains("two fields"));
  CHECK_THAT(error_of("time_system gps\n1001 nan\n"),
             Catch::Contains("events.txt:2:") && Catch::Contains("'nan'"));
  CHECK_THAT(error_of("time_system gps\n1001 1.5\n1001 2.5\n"),
             Catch::Contains("events.txt:3:") && Catch::Contains("twice"));
  CHECK_THAT(error_of("# nothing\n"), Catch::Contains("empty events file"));
  CHECK_THROWS_WITH(io::read_events_file("/nonexistent/e.txt", "e.txt"),
                    Catch::Contains("cannot read events file") && Catch::Contains("e.txt"));
}
