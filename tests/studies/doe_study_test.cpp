// The paper's design of experiments (§4.1-4.2) at reduced resolution: the paper's
// qualitative results must hold.
#include <catch2/catch.hpp>

#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "studies/experiments/paper_doe_study.hpp"

using namespace cdpr;

TEST_CASE("Paper DOE at small N: tests 1 and 6 lowest, test 7 highest, |J:r_p| largest",
          "[studies][doe]") {
  studies::StudyContext ctx;
  ctx.robot = core::preset_robot("cdpr4");
  ctx.out_dir = "test_out/doe";
  studies::ExperimentSettings settings;
  settings.points = 1000;
  settings.rw_spacing = 0.25;
  const nlohmann::json summary = studies::run_paper_doe_study(ctx, settings);

  std::map<int, double> index;
  for (const auto& run : summary["runs"]) index[run["test"].get<int>()] = run["index"];
  REQUIRE(index.size() == 8);
  std::vector<std::pair<double, int>> ranked;
  for (const auto& [test, value] : index) ranked.emplace_back(value, test);
  std::sort(ranked.begin(), ranked.end());
  CHECK(std::set<int>{ranked[0].second, ranked[1].second} == std::set<int>{1, 6});
  CHECK(ranked[7].second == 7);
  // Table 2: test 1 is SR, h and r_p low; test 7 DR, h high, r_p low.
  CHECK(summary["runs"][0]["joint"] == "sr");
  CHECK(summary["runs"][6]["joint"] == "dr");
  CHECK(summary["runs"][6]["h"] == 0.150);
  CHECK(summary["runs"][6]["r_p"] == 0.035);

  const auto& effects = summary["effects"];
  REQUIRE(effects.size() == 7);
  double largest = 0.0;
  std::string largest_label;
  for (const auto& [label, value] : effects.items()) {
    if (std::abs(value.get<double>()) > largest) largest = std::abs(value.get<double>()), largest_label = label;
  }
  CHECK(largest_label == "J:r_p");
  CHECK(effects["J:r_p"].get<double>() < 0.0);
  CHECK(std::abs(effects["J:h:r_p"].get<double>()) < std::abs(effects["J:h"].get<double>()));
  CHECK(summary["yates_vs_least_squares_max_difference"].get<double>() < 1e-12);
  // Effects are differences of means: reconstruct one from the responses.
  const double J = (index[5] + index[6] + index[7] + index[8] - index[1] - index[2] - index[3] - index[4]) / 4;
  CHECK(effects["J"].get<double>() == Approx(J).epsilon(1e-12));
  // RW_C is inside every RW_max.
  for (const auto& run : summary["runs"]) {
    for (int k = 0; k < 3; ++k) {
      CHECK(summary["rw_c"]["min"][k].get<double>() >= run["rw_max"]["min"][k].get<double>() - 1e-12);
      CHECK(summary["rw_c"]["max"][k].get<double>() <= run["rw_max"]["max"][k].get<double>() + 1e-12);
    }
  }
}

TEST_CASE("Paper DOE: Table 2 numbering and bad settings", "[studies][doe]") {
  // Standard order varies J fastest; Table 2 varies r_p fastest.
  CHECK(studies::paper_test_number(0) == 1);
  CHECK(studies::paper_test_number(1) == 5);
  CHECK(studies::paper_test_number(2) == 3);
  CHECK(studies::paper_test_number(4) == 2);
  CHECK(studies::paper_test_number(7) == 8);
  CHECK_THROWS_WITH(studies::index_grid(core::AxisBox{core::Vec3::Zero(), core::Vec3::Ones()}, 3),
                    Catch::Matchers::Contains("--points = 3 must be at least 8"));
  const auto grid = studies::index_grid(core::AxisBox{core::Vec3::Zero(), core::Vec3::Ones()}, 250000);
  CHECK(grid.n == std::array<int, 3>{63, 63, 63});
}
