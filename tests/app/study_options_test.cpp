// Study options on the command line: strict numbers, limits, defaults kept when not given.
#include <catch2/catch.hpp>

#include "app/study_options.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

namespace {

struct Parsed {
  std::size_t points = 250000;
  double spacing = 0.05;
  std::vector<double> limits{0.05, 0.15};
  bool flag = false;
};

// Parses `args` (last first, as CLI11 takes them) into a fresh Parsed.
Parsed parse(std::vector<std::string> args) {
  Parsed p;
  CLI::App app;
  app::StudyOptions options;
  options.add(app, {studies::StudyOption::within("--points", "N", &p.points, 8),
                    studies::StudyOption::above("--spacing", "m", &p.spacing, 0.0, 1.0),
                    studies::StudyOption::within("--limit", "m", &p.limits, 0.0),
                    studies::StudyOption::plain("--flag", "a switch", &p.flag)});
  std::reverse(args.begin(), args.end());
  app.parse(args);
  options.apply(app);
  return p;
}

}  // namespace

TEST_CASE("Study options: values parsed strictly and stored, defaults kept", "[cli]") {
  const Parsed defaults = parse({});
  CHECK(defaults.points == 250000);
  CHECK(defaults.limits == std::vector<double>{0.05, 0.15});
  const Parsed given = parse({"--points", "27000", "--spacing", "0.25", "--limit", "0.1,0.2,0.3", "--flag"});
  CHECK(given.points == 27000);
  CHECK(given.spacing == 0.25);
  CHECK(given.limits == std::vector<double>{0.1, 0.2, 0.3});
  CHECK(given.flag);
}

TEST_CASE("Study options: every limit named with the value", "[cli]") {
  CHECK_THROWS_WITH(parse({"--points", "7"}), Contains("--points = 7 must be at least 8"));
  CHECK_THROWS_WITH(parse({"--points", "8.5"}), Contains("--points = 8.5 must be a whole number"));
  CHECK_THROWS_WITH(parse({"--points", "1e30"}), Contains("--points = 1e30 must be at most"));
  CHECK_THROWS_WITH(parse({"--points", "12abc"}), Contains("--points \"12abc\": \"12abc\" is not a number"));
  CHECK_THROWS_WITH(parse({"--spacing", "0"}), Contains("--spacing = 0 must be > 0"));
  CHECK_THROWS_WITH(parse({"--spacing", "2"}), Contains("--spacing = 2 must be at most 1"));
  CHECK_THROWS_WITH(parse({"--spacing", "inf"}), Contains("--spacing = inf must be a finite number"));
  CHECK_THROWS_WITH(parse({"--limit", "0.1,x"}), Contains("\"x\" is not a number"));
}
