// --timing's table: parts nested as they ran, in the order they started, and the rest of the
// total so that the shares add up (no time is asserted: only the structure and the sums).
#include <catch2/catch.hpp>

#include <sstream>

#include "engine/run_timing.hpp"

using cdpr::engine::RunTiming;

TEST_CASE("Run timing: parts nested in their order, the rest making up the total", "[engine][timing]") {
  RunTiming timing;
  {
    const RunTiming::Scope outer(&timing, "outer");
    { const RunTiming::Scope inner(&timing, "inner"); }
    { const RunTiming::Scope second(&timing, "second"); }
  }
  { const RunTiming::Scope last(&timing, "last"); }
  const std::vector<RunTiming::Part> parts = timing.parts();
  REQUIRE(parts.size() == 4);
  CHECK(parts[0].name == "outer");
  CHECK(parts[0].depth == 0);
  CHECK(parts[1].name == "inner");
  CHECK(parts[1].depth == 1);
  CHECK(parts[2].depth == 1);
  CHECK(parts[3].depth == 0);
  CHECK(parts[0].seconds >= parts[1].seconds + parts[2].seconds);  // a part holds its own parts
  std::ostringstream out;
  const double total = parts[0].seconds + parts[3].seconds + 1.0;
  timing.print(out, total);
  CHECK_THAT(out.str(), Catch::Contains("outer") && Catch::Contains("    inner") && Catch::Contains("the rest"));
  CHECK_THAT(out.str(), Catch::Contains("1.000 s"));  // the rest: the total less the parts of depth 0
  const RunTiming::Scope none(nullptr, "not timed");  // a null timing times nothing
}
