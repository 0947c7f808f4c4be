// ObservationRows holds up to three rows inline and more on the heap; both
// behave as the std::vector they replace: values kept through growth, copies
// independent, a moved-from list empty.
#include "alidade/models/pipeline/observation_rows.hpp"

#include <catch2/catch.hpp>

#include <numeric>
#include <vector>

using alidade::models::ObservationRows;

TEST_CASE("observation rows: inline and on the heap, like a std::vector", "[models][rows]") {
  for (const std::size_t n : {std::size_t{0}, std::size_t{2}, std::size_t{3}, std::size_t{17}}) {
    INFO("rows " << n);
    std::vector<double> reference(n);
    std::iota(reference.begin(), reference.end(), 0.5);
    ObservationRows<double> rows;
    for (const double v : reference) rows.push_back(v);
    CHECK(rows.to_vector() == reference);

    ObservationRows<double> copy = rows;
    if (n > 0) copy[0] = -1.0;
    CHECK(rows.to_vector() == reference);  // the copy owns its rows

    ObservationRows<double> moved = std::move(rows);
    CHECK(moved.to_vector() == reference);
    CHECK(rows.empty());  // NOLINT(bugprone-use-after-move): the documented moved-from state
    rows = moved;
    CHECK(rows == moved);

    ObservationRows<double> resized;
    resized.resize(n, 2.0);
    CHECK(resized.to_vector() == std::vector<double>(n, 2.0));
  }
}
