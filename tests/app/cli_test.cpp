// The `cdpr` command line driven in-process, like a user would.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/run_cli.hpp"
#include "core/robot/robot.hpp"
#include "engine/version.hpp"
#include "tests/sanitized.hpp"
#include "tests/temp_dir.hpp"

using Catch::Matchers::Contains;

namespace {

struct Run {
  int code;
  std::string out, err;
};

Run run_cdpr(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int code = cdpr::app::run_cli(args, out, err);
  return {code, out.str(), err.str()};
}

}  // namespace

TEST_CASE("cdpr point --json follows the schema and MODEL.md §7", "[cli]") {
  const Run run = run_cdpr({"point", "--robot", "cdpr4", "--joint", "sr", "--at", "0.5,-0.3,1.0",
                        "--json"});
  REQUIRE(run.code == 0);
  const auto doc = nlohmann::json::parse(run.out);
  CHECK(doc["feasible"] == true);
  CHECK(doc["set"] == nlohmann::json::array({2, 3, 4}));
  CHECK(doc["error"].get<double>() == Approx(0.112013).margin(1e-5));
  CHECK(doc["p"][2].get<double>() == Approx(1.109810).margin(1e-5));
  CHECK(doc["tensions"][0].get<double>() == Approx(2032.5).margin(0.5));
  REQUIRE(doc["candidates"].size() == 2);
  for (const auto& c : doc["candidates"]) {
    for (const char* key : {"set", "status", "feasible", "p", "error", "tensions", "iterations"}) {
      CHECK(c.contains(key));
    }
  }
  CHECK(doc["p_des"] == nlohmann::json::array({0.5, -0.3, 1.0}));
}

TEST_CASE("cdpr point: negative coordinates as users type them", "[cli]") {
  const Run spaced = run_cdpr({"point", "--at", "-1.2,0.5,2", "--json"});
  const Run joined = run_cdpr({"point", "--at=-1.2,0.5,2", "--json"});
  REQUIRE(spaced.code == 0);
  REQUIRE(joined.code == 0);
  CHECK(spaced.out == joined.out);
  CHECK(nlohmann::json::parse(spaced.out)["p_des"][0] == -1.2);
}

TEST_CASE("cdpr point: no feasible set gives nulls, not a crash", "[cli]") {
  const Run run = run_cdpr({"point", "--at", "0,-2.4,4.95", "--json"});
  REQUIRE(run.code == 0);
  const auto doc = nlohmann::json::parse(run.out);
  CHECK(doc["feasible"] == false);
  CHECK(doc["p"].is_null());
  CHECK(doc["error"].is_null());
  CHECK(doc["set"].is_null());
}

TEST_CASE("cdpr point: human-readable output names the set and error", "[cli]") {
  const Run run = run_cdpr({"point", "--robot", "cdpr3", "--joint", "dr", "--at", "0.3,0.2,2.5"});
  REQUIRE(run.code == 0);
  CHECK_THAT(run.out, Contains("set            A123") && Contains("59.750 mm"));
}

TEST_CASE("cdpr compensate: the compensated command reaches p_des, the standard one does not", "[cli][compensation]") {
  const Run run = run_cdpr({"compensate", "--robot", "cdpr4", "--joint", "dr", "--at", "0.5,-0.3,1.5", "--json"});
  REQUIRE(run.code == 0);
  const auto doc = nlohmann::json::parse(run.out);
  CHECK(doc["feasible"] == true);
  CHECK(doc["compensated"]["error"].get<double>() <= 1e-9);
  CHECK(doc["standard"]["error"].get<double>() > 1e-4);  // DR's pulleys move the platform by millimetres
  REQUIRE(doc["cables"].size() == 3);
  for (const auto& cable : doc["cables"]) {
    // DR at this pose: the stretch exceeds the pulley's extra path, so every cable is commanded shorter.
    CHECK(cable["correction"].get<double>() < 0.0);
    CHECK(cable["tension"].get<double>() > 0.0);
  }
  CHECK((doc["set"] == doc["candidates"][0]["set"] || doc["set"] == doc["candidates"][1]["set"]));
  const Run text = run_cdpr({"compensate", "--robot", "cdpr4", "--at", "0.5,-0.3,1.5"});
  REQUIRE(text.code == 0);
  CHECK_THAT(text.out, Contains("L0 comp. (m)") && Contains("compensated") && Contains("error 0.000000 mm"));
  // At the centre every set leaves one cable at 0 N, which --strict refuses: nothing to command.
  const Run none = run_cdpr({"compensate", "--strict", "--at", "0,0,2", "--json"});
  REQUIRE(none.code == 0);
  const auto nothing = nlohmann::json::parse(none.out);
  CHECK(nothing["feasible"] == false);
  CHECK((nothing["set"].is_null() && nothing["cables"].is_null() && nothing["compensated"].is_null()));
  CHECK(nothing["candidates"].size() == 4);
  const Run outside = run_cdpr({"compensate", "--at", "0,0,9"});
  CHECK(outside.code != 0);
  CHECK_THAT(outside.err, Contains("point z = 9 m is outside the frame"));
}

TEST_CASE("cdpr compensate: every cable of CDPR4 and of a tilted CoGiRo is commanded and reaches p_des",
          "[cli][compensation]") {
  const Run all = run_cdpr({"compensate", "--cables", "all", "--at", "0.5,-0.3,1.5", "--json"});
  REQUIRE(all.code == 0);
  const auto four = nlohmann::json::parse(all.out);
  CHECK(four["feasible"] == true);
  CHECK(four["cables"].size() == 4);
  CHECK(four["distribution"]["residual"].get<double>() <= 1e-7);
  CHECK(four["compensated"]["error"].get<double>() <= 1e-9);
  CHECK(four["standard"]["error"].get<double>() > 0.05);  // SR pulleys and stretch: about 0.1 m
  const Run tilted = run_cdpr({"compensate", "--robot", "cogiro", "--at", "1,-0.5,2", "--rpy", "3,-2,5",
                               "--min-tension", "300", "--json"});
  REQUIRE(tilted.code == 0);
  const auto eight = nlohmann::json::parse(tilted.out);
  CHECK(eight["feasible"] == true);
  REQUIRE(eight["cables"].size() == 8);
  for (const auto& cable : eight["cables"]) CHECK(cable["tension"].get<double>() >= 300.0 - 1e-9);
  CHECK(eight["compensated"]["error"].get<double>() <= 1e-9);
  CHECK(eight["compensated"]["orientation_error"].get<double>() <= 1e-9);
  CHECK(eight["standard"]["orientation_error"].get<double>() > 1e-4);
  CHECK(eight["distribution"]["lower"] == 300.0);
  const Run text = run_cdpr({"compensate", "--robot", "cogiro", "--at", "1,-0.5,2", "--rpy", "3,-2,5"});
  REQUIRE(text.code == 0);
  CHECK_THAT(text.out, Contains("Pott's improved closed form in [0, 4000] N") && Contains("orientation error 0.000000 mrad"));
  // Eight cables of at most 4000 N cannot hold 5000 kg (49 kN).
  const Run weak = run_cdpr({"compensate", "--robot", "cogiro", "--at", "1,-0.5,2", "--mass", "5000"});
  REQUIRE(weak.code == 0);
  CHECK_THAT(weak.out, Contains("no tension distribution in [0, 4000] N holds the platform"));
  const Run rigid = run_cdpr({"compensate", "--robot", "cogiro", "--rigid", "--at", "1,-0.5,2"});
  CHECK(rigid.code != 0);
  CHECK_THAT(rigid.err, Contains("needs elastic cables"));
}

TEST_CASE("cdpr compensate --grid: a correction table and its interpolation error, bad input refused first",
          "[cli][compensation]") {
  const cdpr::test::TempDir dir;
  const Run run = run_cdpr({"compensate", "--grid", "0.25", "--box=-1,-1,1:1,1,2", "--out", dir.file("t"), "--quiet"});
  REQUIRE(run.code == 0);
  CHECK_THAT(run.out, Contains("9 x 9 x 5 nodes") && Contains("measured order") && Contains("spacing for 0.1 mm"));
  for (const char* file : {"corrections.csv", "table.json", "corrections.h"}) CHECK(std::filesystem::exists(dir.file("t") + "/" + file));
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"--grid", "0.25", "--box=-1,-1,1:1,1,2", "--at", "0,0,2"}, "not both"},
      {{"--grid", "0.25"}, "--grid needs --box MIN:MAX"},
      {{"--grid", "0.25", "--box=-1,-1,1:9,1,2"}, "corner (9, -1, 1) m is outside the frame"},
      {{"--grid", "0.25", "--box=-1,-1,1"}, "expected MIN:MAX"},
      {{"--grid", "0.001", "--box=-1,-1,1:1,1,2", "--max-memory", "0.001"}, "more than the budget of 0.001 GiB"},
      {{}, "--at X,Y,Z (one pose) or --grid SPACING --box MIN:MAX (a table) is required"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"compensate", "--out", dir.file("refused")};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const Run refused = run_cdpr(args);
    INFO(c.message);
    CHECK(refused.code != 0);
    CHECK_THAT(refused.err, Contains(c.message));
    CHECK_FALSE(std::filesystem::exists(dir.file("refused")));
  }
}

TEST_CASE("cdpr calibrate simulate: a measurement file from a true robot with offsets", "[cli][calibration]") {
  const cdpr::test::TempDir dir;
  std::ofstream(dir.file("poses.csv")) << "x_des,y_des,z_des\n0.5,-0.3,1.5\n-1,0.5,2.5\n0,-2.4,4.95\n";
  std::ofstream(dir.file("true.json")) << R"({ "name": "lab", "pulleys": [[-2.5,-2.5,5], [2.5,-2.5,5], [2.5,2.5,5], [-2.5,2.5,5]],
  "winches": [[-2.5,-2.5,0], [2.5,-2.5,0], [2.5,2.5,0], [-2.5,2.5,0]], "platform_mass": 300,
  "cable": { "young_modulus": 102.2e9, "diameter": 0.004, "max_tension": 5140, "length_offset_per_cable": [0.01, 0.01, 0.01, 0.01] },
  "pulley": { "joint": "sr", "lever_arm": 0.1, "radius": 0.0665 } })";
  const Run run = run_cdpr({"calibrate", "simulate", "--robot", dir.file("true.json"), "--nominal", "cdpr4", "--poses",
                            dir.file("poses.csv"), "--out", dir.file("m.csv"), "--noise", "0", "--cables", "all"});
  REQUIRE(run.code == 0);
  CHECK_THAT(run.out, Contains("2 of 3 poses measured") && Contains("pose 3: not measured"));
  std::ifstream measured(dir.file("m.csv"));
  std::string header, first;
  std::getline(measured, header);
  std::getline(measured, first);
  CHECK(header == "x_des,y_des,z_des,L0_1,L0_2,L0_3,L0_4,x,y,z,sigma");
  const Run point = run_cdpr({"point", "--cables", "all", "--at", "0.5,-0.3,1.5", "--json"});
  const double z_nominal = nlohmann::json::parse(point.out)["p"][2].get<double>();
  CHECK(std::stod(first.substr(first.rfind(',', first.rfind(',') - 1) + 1)) < z_nominal - 0.005);  // longer cables: lower
  const Run missing = run_cdpr({"calibrate", "simulate", "--poses", dir.file("nope.csv"), "--out", dir.file("x.csv")});
  CHECK(missing.code != 0);
  CHECK_THAT(missing.err, Contains("cannot read"));
}

namespace {

// 18 measurements of a lab robot (pulleys and offsets a few mm off cdpr4) into DIR/m.csv.
void simulate_lab_campaign(const cdpr::test::TempDir& dir) {
  {
    std::ofstream poses(dir.file("poses.csv"));
    poses << "x_des,y_des,z_des\n";
    for (double x : {-1.0, 0.0, 1.0}) {
      for (double y : {-1.0, 0.0, 1.0}) {
        for (double z : {1.0, 2.5}) poses << x << "," << y << "," << z << "\n";
      }
    }
  }
  std::ofstream(dir.file("true.json")) << R"({ "name": "lab", "pulleys": [[-2.503,-2.5,5], [2.5,-2.498,5.002], [2.5,2.5,5], [-2.5,2.5,4.997]],
  "winches": [[-2.503,-2.5,0], [2.5,-2.498,0], [2.5,2.5,0], [-2.5,2.5,0]], "platform_mass": 300,
  "cable": { "young_modulus": 102.2e9, "diameter": 0.004, "max_tension": 5140, "length_offset_per_cable": [0.004, -0.003, 0.002, 0.001] },
  "pulley": { "joint": "sr", "lever_arm": 0.1, "radius": 0.0665 } })";
  REQUIRE(run_cdpr({"calibrate", "simulate", "--robot", dir.file("true.json"), "--nominal", "cdpr4", "--poses", dir.file("poses.csv"),
                    "--out", dir.file("m.csv"), "--seed", "4"}).code == 0);
}

}  // namespace

TEST_CASE("cdpr calibrate fit: simulate, fit, and use the calibrated robot", "[cli][calibration]") {
  const cdpr::test::TempDir dir;
  simulate_lab_campaign(dir);
  const Run fit = run_cdpr({"calibrate", "fit", "--robot", "cdpr4", "--measurements", dir.file("m.csv"), "--identify",
                            "pulleys[1].x,pulleys[2].y,pulleys[*].z,cables[*].length_offset", "--out", dir.file("fit")});
  INFO(fit.out << fit.err);
  REQUIRE(fit.code == 0);
  CHECK_THAT(fit.out, Contains("10 parameters from 18 measurements") && Contains("rank 10 of 10"));
  for (const char* file : {"calibrated_robot.json", "summary.json", "residuals.csv", "report.md", "residuals.gp"}) {
    CHECK(std::filesystem::exists(dir.file("fit/") + file));
  }
  const auto summary = nlohmann::json::parse(std::ifstream(dir.file("fit/summary.json")));
  REQUIRE(summary["parameters"].size() == 10);
  CHECK(summary["parameters"][0]["name"] == "pulleys[1].x");
  CHECK(std::abs(summary["parameters"][0]["estimate"].get<double>() + 2.503) < 3 * summary["parameters"][0]["sigma"].get<double>());
  CHECK(summary["residual_rms_after"].get<double>() < 0.2e-3);
  CHECK(summary["residual_rms_before"].get<double>() > 1e-3);
  CHECK(summary["correlation"].size() == 10);
  CHECK(summary["identifiability"]["rank"] == 10);
  // The calibrated robot file is a robot file like any other.
  const Run point = run_cdpr({"point", "--robot", dir.file("fit/calibrated_robot.json"), "--at", "0.5,-0.3,1.5", "--json"});
  CHECK(point.code == 0);
  // Compensation with the calibrated model, the robot drawn from the fit's uncertainty: below
  // a millimetre where the standard controller is off by centimetres.
  const Run compensated = run_cdpr({"compensate", "--from-calibration", dir.file("fit"), "--at", "0.5,-0.3,1.5", "--json"});
  INFO(compensated.err);
  REQUIRE(compensated.code == 0);
  const auto residual = nlohmann::json::parse(compensated.out);
  CHECK(residual["truths"] == 64);
  CHECK(residual["failures"] == 0);
  CHECK(residual["mean_error"].get<double>() < 1e-3);
  CHECK(residual["mean_error"].get<double>() > 0.0);
}

TEST_CASE("cdpr calibrate fit: a rank-deficient fit and an unknown parameter", "[cli][calibration]") {
  const cdpr::test::TempDir dir;
  simulate_lab_campaign(dir);

  // A combination the poses cannot see: reported, exit 0, no NaN (the JSON holds numbers).
  const Run rank = run_cdpr({"calibrate", "fit", "--robot", "cdpr4", "--measurements", dir.file("m.csv"), "--identify",
                             "platform_mass,cable.young_modulus", "--out", dir.file("rank")});
  REQUIRE(rank.code == 0);
  CHECK_THAT(rank.out, Contains("rank 1 of 2") && Contains("not identifiable: moving"));
  const auto deficient = nlohmann::json::parse(std::ifstream(dir.file("rank/summary.json")));
  CHECK(deficient["identifiability"]["not_identifiable"].size() == 1);
  for (const auto& p : deficient["parameters"]) CHECK(p["sigma"].is_number());

  const Run unknown = run_cdpr({"calibrate", "fit", "--measurements", dir.file("m.csv"), "--identify", "pulleys[*].q", "--out",
                               dir.file("bad")});
  CHECK(unknown.code != 0);
  CHECK_THAT(unknown.err, Contains("unknown parameter \"pulleys[1].q\""));
  CHECK_FALSE(std::filesystem::exists(dir.file("bad")));
  const Run anchors = run_cdpr({"calibrate", "fit", "--measurements", dir.file("m.csv"), "--identify", "platform.anchors[1].x",
                               "--out", dir.file("bad")});
  CHECK(anchors.code != 0);
  CHECK_THAT(anchors.err, Contains("point-mass platform"));
  // The fit's model, and only it, is the one its uncertainty belongs to.
  const Run other_model = run_cdpr({"compensate", "--from-calibration", dir.file("rank"), "--at", "0.5,-0.3,1.5", "--cables", "all"});
  CHECK(other_model.code != 0);
  CHECK_THAT(other_model.err, Contains("the fit was made with the model"));
  const Run table = run_cdpr({"compensate", "--from-calibration", dir.file("rank"), "--grid", "0.5", "--box", "-1,-1,1:1,1,2",
                             "--out", dir.file("table")});
  CHECK(table.code != 0);
  CHECK_THAT(table.err, Contains("--from-calibration takes --at"));
}

TEST_CASE("cdpr calibrate design: poses a simulation and a fit read", "[cli][calibration]") {
  const cdpr::test::TempDir dir;
  const Run design = run_cdpr({"calibrate", "design", "--identify", "cables[*].length_offset,cable.young_modulus", "--poses", "8",
                               "--candidates", "300", "--out", dir.file("design")});
  INFO(design.out << design.err);
  REQUIRE(design.code == 0);
  CHECK_THAT(design.out, Contains("8 poses from") && Contains("predicted sigma"));
  const auto doc = nlohmann::json::parse(std::ifstream(dir.file("design/design.json")));
  CHECK(doc["designed"]["criterion"].get<double>() >= doc["random"]["best"].get<double>());
  CHECK(doc["parameters"].size() == 5);
  REQUIRE(run_cdpr({"calibrate", "simulate", "--poses", dir.file("design/poses.csv"), "--out", dir.file("m.csv")}).code == 0);
  CHECK(run_cdpr({"calibrate", "fit", "--measurements", dir.file("m.csv"), "--identify", "cables[*].length_offset", "--out",
                  dir.file("fit")}).code == 0);
  const Run few = run_cdpr({"calibrate", "design", "--identify", "pulleys[*].x,pulleys[*].y", "--poses", "2", "--out", dir.file("few")});
  CHECK(few.code != 0);
  CHECK_THAT(few.err, Contains("6 coordinates for 8 parameters"));
}

TEST_CASE("cdpr calibrate on a rigid platform: orientations designed, simulated, fitted", "[cli][calibration]") {
  const cdpr::test::TempDir dir;
  const Run design = run_cdpr({"calibrate", "design", "--robot", "cogiro", "--identify", "cables[*].length_offset", "--poses", "6",
                               "--candidates", "120", "--box", "-5.5,-5,1.8:0.6,-0.2,3.9", "--out", dir.file("design")});
  INFO(design.out << design.err);
  REQUIRE(design.code == 0);
  CHECK(nlohmann::json::parse(std::ifstream(dir.file("design/design.json")))["orientation_measured"] == true);
  REQUIRE(run_cdpr({"calibrate", "simulate", "--robot", "cogiro", "--poses", dir.file("design/poses.csv"), "--out", dir.file("m.csv"),
                    "--noise-rotation", "2e-4"}).code == 0);
  std::ifstream measured(dir.file("m.csv"));
  std::string header;
  std::getline(measured, header);
  CHECK_THAT(header, Contains(",x,y,z,sigma,roll,pitch,yaw,sigma_rot"));
  const Run fit = run_cdpr({"calibrate", "fit", "--robot", "cogiro", "--measurements", dir.file("m.csv"), "--identify",
                            "cables[*].length_offset", "--out", dir.file("fit")});
  INFO(fit.out << fit.err);
  REQUIRE(fit.code == 0);
  CHECK_THAT(fit.out, Contains("orientation") && Contains("mrad") && Contains("(6 rows)"));
  const auto summary = nlohmann::json::parse(std::ifstream(dir.file("fit/summary.json")));
  CHECK(summary["oriented_measurements"] == 6);
  CHECK(summary["rotation_rms_after"].get<double>() > 0.0);
  CHECK(summary["rotation_rms_after"].get<double>() < 6e-4);
  for (const auto& p : summary["parameters"]) CHECK(std::abs(p["estimate"].get<double>()) < 4 * p["sigma"].get<double>());
  std::ifstream residuals(dir.file("fit/residuals.csv"));
  std::getline(residuals, header);
  CHECK_THAT(header, Contains("sigma_rot,before_rx") && Contains("after_rz,normalised"));

  // A tracker of positions only; an orientation where there is none; half an orientation.
  REQUIRE(run_cdpr({"calibrate", "simulate", "--robot", "cogiro", "--poses", dir.file("design/poses.csv"), "--out",
                    dir.file("p.csv"), "--positions-only"}).code == 0);
  std::ifstream positions(dir.file("p.csv"));
  std::getline(positions, header);
  CHECK_THAT(header, !Contains("roll"));
  std::ofstream(dir.file("oriented.csv")) << "x_des,y_des,z_des,x,y,z,roll,pitch,yaw\n0,0,2,0,0,2,0,0,0\n";
  const Run point_mass = run_cdpr({"calibrate", "fit", "--robot", "cdpr4", "--measurements", dir.file("oriented.csv"), "--identify",
                                   "cables[1].length_offset", "--out", dir.file("bad")});
  CHECK(point_mass.code != 0);
  CHECK_THAT(point_mass.err, Contains("point mass"));
  std::ofstream(dir.file("half.csv")) << "x_des,y_des,z_des,x,y,z,roll,pitch\n-2,-2,2,-2,-2,2,0,0\n";
  const Run half = run_cdpr({"calibrate", "fit", "--robot", "cogiro", "--measurements", dir.file("half.csv"), "--identify",
                             "cables[1].length_offset", "--out", dir.file("bad")});
  CHECK(half.code != 0);
  CHECK_THAT(half.err, Contains("roll, pitch and yaw go together"));
  CHECK_FALSE(std::filesystem::exists(dir.file("bad")));
}

TEST_CASE("cdpr bench calibration runs on small sizes (its times are not checked)", "[cli][calibration]") {
  const Run run = run_cdpr({"bench", "calibration", "--measurements", "20", "--candidates", "60", "--poses", "8"});
  INFO(run.err);
  REQUIRE(run.code == 0);
  CHECK_THAT(run.out, Contains("fit of 20 measurements") && Contains("design of 8 poses from 60 candidates"));
}

TEST_CASE("cdpr: bad input is rejected with a clear message and a non-zero exit", "[cli]") {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const cdpr::test::TempDir dir;
  const cdpr::test::WorkingDirectory in(dir.path());  // a regression that wrote ./out would write here
  const std::string file = dir.file("bad_robot.json");
  const std::string out = dir.file("out");
  std::ofstream(file) << "{ \"name\": \"x\", \"pulleys\": [[0,0,1]] ";
  const std::vector<Case> cases = {
      {{"point", "--at", "0,0,1", "--joint", "sr", "--h", "0.03", "--rp", "0.05"},
       "lever arm h = 0.03 m must be at least the radius r_p = 0.05 m"},
      {{"point", "--at", "0,0,1", "--rp", "0"}, "r_p = 0 must be finite and > 0"},
      {{"point", "--at", "0,0,1", "--rp", "-0.01"}, "r_p = -0.01 must be finite and > 0"},
      {{"point", "--at", "0,0,1", "--E", "0"}, "young_modulus = 0 must be finite and > 0"},
      {{"point", "--at", "nan,0,1"}, "non-finite coordinate"},
      {{"point", "--at", "0,0,7"}, "z = 7 m is outside the frame"},
      {{"point", "--at", "9,0,1"}, "outside the top view"},
      {{"point", "--at", "1,2"}, "must be 3 comma-separated numbers"},
      {{"point", "--at", "1,2,3,4"}, "must be 3 comma-separated numbers"},
      {{"point", "--at", "1,2,"}, "\"\" is not a number"},
      {{"study", "doe", "--h", "0.12"}, "--h is not used here"},
      {{"study", "section3", "--joint", "dr"}, "--joint is not used here"},
      {{"study", "young", "--sr-star", "0.1x,0.03"}, "\"0.1x\" is not a number"},
      {{"study", "young", "--dr-star", "0.1,0.03,9"}, "must be 2 comma-separated numbers"},
      {{"study", "plane", "--z", "9", "--out", out}, "plane z = 9 m is outside the frame"},
      {{"study", "plane", "--n", "100000000", "--out", out}, "plane grid 100000000 x 100000000 has 1e+16 points"},
      {{"study", "plane", "--n", "1", "--out", out}, "--n = 1 must be at least 2"},
      {{"study", "plane", "--n", "2.5", "--out", out}, "--n = 2.5 must be a whole number"},
      {{"study", "plane", "--n", "1e12", "--out", out}, "--n = 1e12 must be at most 2147483647"},
      {{"study", "doe", "--points", "0", "--out", out}, "--points = 0 must be at least 8"},
      {{"study", "doe", "--points", "-3", "--out", out}, "--points = -3 must be at least 8"},
      {{"study", "doe", "--rw-spacing", "0", "--out", out}, "--rw-spacing = 0 must be > 0"},
      {{"study", "optimum", "--n-rp", "2", "--out", out}, "--n-rp = 2 must be at least 3"},
      {{"study", "young", "--n-e", "1", "--out", out}, "--n-e = 1 must be at least 2"},
      {{"study", "young", "--sr-star", "0.02,0.035", "--out", out}, "lever arm h = 0.02 m must be at least the radius"},
      {{"study", "volume", "--cell", "abc", "--out", out}, "--cell \"abc\": \"abc\" is not a number"},
      {{"study", "volume", "--limit", "0.05,-0.1", "--out", out}, "--limit = -0.1 must be at least 0"},
      {{"study", "volume", "--cell", "0.0001", "--out", out}, "volume grid at 0.0001 m cells has"},
      {{"study", "workspace", "--spacing", "-1", "--out", out}, "--spacing = -1 must be > 0"},
      {{"study", "workspace", "--threads", "-1", "--out", out}, "--threads = -1 must be at least 0"},
      {{"study", "workspace", "--max-memory", "0", "--out", out}, "--max-memory = 0 must be > 0"},
      {{"study", "path", "--from", "0,0,9", "--out", out}, "point z = 9 m is outside the frame"},
      {{"study", "path", "--spacing", "nan", "--out", out}, "--spacing = nan must be a finite number"},
      {{"check", "--points", "5", "--out", out}, "--points = 5 must be at least 8"},
      {{"study", "paper", "--quick", "--points", "5", "--out", out}, "--points = 5 must be at least 8"},
      {{"study", "conventions", "--plane-n", "1", "--out", out}, "--plane-n = 1 must be at least 2"},
      {{"study", "conventions", "--volume-spacing", "0", "--out", out}, "--volume-spacing = 0 must be > 0"},
      {{"point", "--at", "1,x,2"}, "\"x\" is not a number"},
      {{"point", "--at", "0,0,1", "--robot", file}, "malformed JSON"},
      {{"point", "--at", "0,0,1", "--robot", "nope.json"}, "cannot read robot file"},
      {{"point", "--at", "0,0,1", "--joint", "ball"}, "joint \"ball\" is not one of"},
      {{"point", "--at", "0,0,1", "--solver", "magic"}, "solver \"magic\" is not one of"},
      {{"point", "--at", "0,0,1", "--frobnicate"}, "frobnicate"},
      {{"point"}, "--at is required"},
      {{"launch"}, "launch"},
      {{"study", "foo"}, "unknown command \"foo\" for cdpr study"},
      {{"study", "plane", "--limit", "0.1"}, "unexpected arguments: --limit 0.1"},
      {{"study", "path", "--from", "100,0,0"}, "--from 100,0,0: point (100, 0) m is outside the top view"},
      {{"study", "doe", "--E", "1e11", "--h", "0.2"}, "it applies to point, bench solver, study path"},
      {{"study", "workspace", "--max-memory", "1e30"}, "--max-memory = 1e30 must be at most 1024"},
      {{"bench", "solver", "--min-seconds", "inf"}, "--min-seconds = inf must be a finite number"},
  };
  for (const Case& c : cases) {
    INFO("cdpr " << Catch::Detail::stringify(c.args));
    const Run run = run_cdpr(c.args);
    CHECK(run.code != 0);
    CHECK_THAT(run.err + run.out, Contains(c.message));
  }
  // Refused before any work: nothing was written.
  CHECK_FALSE(std::filesystem::exists(out));
  CHECK_FALSE(std::filesystem::exists(dir.file("out")));
}

TEST_CASE("cdpr point --cables all --json: every cable's tension, the slack ones, the residual", "[cli][all_cables]") {
  // At the centre all four cables are taut; low in a corner two cables go slack.
  for (const char* joint : {"sr", "dr"}) {
    const Run centre = run_cdpr({"point", "--cables", "all", "--joint", joint, "--at", "0,0,2.5", "--json"});
    REQUIRE(centre.code == 0);
    const auto doc = nlohmann::json::parse(centre.out);
    CHECK(doc["status"] == "converged");
    CHECK(doc["feasible"] == true);
    REQUIRE(doc["tensions"].size() == 4);
    for (const auto& t : doc["tensions"]) CHECK(t.get<double>() > 0.0);
    CHECK(doc["slack"].empty());
    CHECK(doc["force_residual"].get<double>() <= 1e-7);
    // The best-three model at the same pose: all cables move the error by more than 1 cm.
    const auto best3 = nlohmann::json::parse(run_cdpr({"point", "--joint", joint, "--at", "0,0,2.5", "--json"}).out);
    INFO(joint << ": all " << doc["error"] << " m, best3 " << best3["error"] << " m");
    CHECK(std::abs(doc["p"][2].get<double>() - best3["p"][2].get<double>()) > 0.01);
  }
  const auto wall = nlohmann::json::parse(run_cdpr({"point", "--cables", "all", "--at", "-2.3,-2.3,0.5", "--json"}).out);
  CHECK(wall["slack"].size() >= 1);
  for (const auto& i : wall["slack"]) CHECK(wall["tensions"][i.get<int>() - 1].get<double>() == 0.0);
  // The studies take it (a path: every point of the all-cable model), the paper's refuse it.
  const cdpr::test::TempDir dir;
  const Run path = run_cdpr({"study", "path", "--cables", "all", "--quiet", "--spacing", "0.5", "--out", dir.file("path")});
  INFO(path.err);
  REQUIRE(path.code == 0);
  std::ifstream csv(dir.file("path") + "/path.csv");
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  CHECK_THAT(row, Contains(",all,"));
  const Run doe = run_cdpr({"study", "doe", "--cables", "all", "--out", dir.file("doe")});
  CHECK(doe.code != 0);
  CHECK_THAT(doe.err, Contains("--cables all is not used here"));
  const Run bad = run_cdpr({"point", "--cables", "four", "--at", "0,0,1"});
  CHECK(bad.code != 0);
  CHECK_THAT(bad.err, Contains("--cables \"four\" is not one of best3, all"));
  CHECK_THAT(run_cdpr({"point", "--cables", "all", "--rigid", "--at", "0,0,1"}).err, Contains("needs elastic cables"));
}

TEST_CASE("cdpr bench solver --json reports the benchmark fields", "[cli]") {
  const Run run =
      run_cdpr({"bench", "solver", "--points", "5", "--min-seconds", "0.001", "--json"});
  REQUIRE(run.code == 0);
  const auto doc = nlohmann::json::parse(run.out);
  for (const char* key : {"igm_e_ns", "solve_newton_ns", "solve_paper_ns", "newton_over_igm_e",
                          "paper_over_newton", "threads", "points"}) {
    CHECK(doc.contains(key));
  }
  CHECK(doc["max_pose_gap_m"].get<double>() < 2e-5);
  // The all-cable methods on the same points: the analytic and the Jets' Jacobian agree.
  const auto& methods = doc["all_cables_methods"];
  CHECK(methods["points"] == 5);
  CHECK(methods["force_balance"]["feasible"] == methods["force_balance_jets"]["feasible"]);
  CHECK(methods["force_balance_jets"]["max_pose_gap_m"].get<double>() < 1e-9);
  CHECK(methods["energy"]["ns"].get<double>() > 0.0);  // the default robot has SR pulleys
}

TEST_CASE("cdpr bench index --json: the same boxes, fewer solves, the fields a reader needs", "[cli][index]") {
  const cdpr::test::TempDir dir;
  const cdpr::test::WorkingDirectory in(dir.path());
  const Run run = run_cdpr({"bench", "index", "--points", "1000", "--rw-spacing", "0.25", "--index-cells", "2",
                            "--index-samples", "64", "--reference-cells", "4", "--tolerance", "1e-3", "--robots", "2",
                            "--json"});
  INFO(run.err);
  REQUIRE(run.code == 0);
  const auto doc = nlohmann::json::parse(run.out);
  REQUIRE(doc["rw_max"].size() == 8);
  for (const auto& c : doc["rw_max"]) {
    CHECK(c["same_box"].get<bool>());
    CHECK(c["columns_solves"].get<double>() < c["exhaustive_solves"].get<double>());
  }
  REQUIRE(doc["index"].size() == 2);
  for (const auto& c : doc["index"]) {
    CHECK(c["fast"]["solves"].get<int>() <= 125);
    CHECK(c["reference"]["converged"].get<bool>());
    CHECK(std::abs(c["fast_minus_reference"].get<double>()) < 0.01);
  }
  CHECK(std::filesystem::is_empty(dir.path()));  // a benchmark writes nothing
  CHECK_THAT(run_cdpr({"bench", "index", "--index-cells", "3"}).err, Contains("--index-cells = 3 must be even"));
}

TEST_CASE("cdpr bench index --robot cogiro --json: the plan on the rigid platform and its orientation index", "[cli][index]") {
  const cdpr::test::TempDir dir;
  const cdpr::test::WorkingDirectory in(dir.path());
  // Coarser in a sanitized build (tests/sanitized.hpp): the same assertions.
  using cdpr::test::sized;
  const Run run = run_cdpr({"bench", "index", "--robot", "cogiro", "--points", sized<const char*>("1000", "125"),
                            "--rw-spacing", sized<const char*>("1.0", "2.0"), "--index-cells", "2", "--index-samples",
                            sized<const char*>("64", "8"), "--reference-cells", "2", "--tolerance", "0.5",
                            "--orientation-tolerance", "0.5", "--robots", "9", "--json"});
  INFO(run.err);
  REQUIRE(run.code == 0);
  const auto doc = nlohmann::json::parse(run.out);
  REQUIRE(doc["rw_max"].size() == 8);
  for (const auto& c : doc["rw_max"]) {
    CHECK(c["columns_solves"] == c["exhaustive_solves"]);  // every node: no column search on every cable
  }
  REQUIRE(doc["index"].size() == 9);
  CHECK(doc["index"][8]["robot"] == "none");
  for (const auto& c : doc["index"]) {
    CHECK(c["fast"]["solves"].get<int>() <= 125);
    CHECK(c["fast"]["solves"] == c["fast"]["set_solves"]);  // one equilibrium per node
    REQUIRE(c.contains("orientation"));
    CHECK(c["orientation"]["fast"].get<double>() > 0.0);
    CHECK(c["orientation"]["reference"].get<double>() > 0.0);
  }
  CHECK(std::filesystem::is_empty(dir.path()));
  CHECK_THAT(run_cdpr({"bench", "index", "--robot", "cogiro", "--robots", "10"}).err,
             Contains("--robots = 10 must be at most 9 for cogiro"));
}

TEST_CASE("cdpr study: each subcommand writes to its own default folder", "[cli]") {
  const cdpr::test::TempDir dir;
  const cdpr::test::WorkingDirectory in(dir.path());
  const Run run = run_cdpr({"study", "path", "--quiet", "--spacing", "0.05"});
  REQUIRE(run.code == 0);
  CHECK(std::filesystem::exists("out/path/summary.json"));
  CHECK(std::filesystem::exists("out/path/path.csv"));
  CHECK_FALSE(std::filesystem::exists("out/path/.checkpoint"));
  CHECK_THAT(run.out, Contains("wrote out/path"));
  const Run workspace = run_cdpr({"study", "workspace", "--quiet", "--spacing", "0.5"});
  REQUIRE(workspace.code == 0);
  CHECK(std::filesystem::exists("out/workspace/summary.json"));
  CHECK(std::filesystem::exists("out/path/summary.json"));  // the other study's folder is untouched
}

TEST_CASE("cdpr point on a rigid platform: pose, orientation, every tension, the balance", "[cli][rigid_platform]") {
  const Run run = run_cdpr({"point", "--robot", "cogiro", "--at", "0,0,2", "--rpy", "5,-3,10", "--json"});
  REQUIRE(run.code == 0);
  const auto doc = nlohmann::json::parse(run.out);
  CHECK(doc["status"] == "converged");
  CHECK(doc["feasible"] == true);
  for (const char* key : {"p", "R", "rpy", "error", "orientation_error", "tensions", "slack", "min_stiffness_eigenvalue",
                          "force_residual", "moment_residual", "p_des", "rpy_des"}) {
    CHECK(doc.contains(key));
  }
  CHECK(doc["tensions"].size() == 8);
  CHECK(doc["force_residual"].get<double>() <= 1e-7);
  CHECK(doc["moment_residual"].get<double>() <= 1e-7);
  CHECK(doc["rpy_des"][2].get<double>() == Approx(10.0 * M_PI / 180.0));
  CHECK(doc["orientation_error"].get<double>() > 0.0);
  CHECK(doc["min_stiffness_eigenvalue"].get<double>() > 0.0);
  const Run text = run_cdpr({"point", "--robot", "cogiro", "--at", "0,0,2", "--rpy", "5,-3,10"});
  CHECK_THAT(text.out, Contains("orientation err") && Contains("mrad") && Contains("slack cables"));
}

TEST_CASE("cdpr on a rigid platform: bad orientations refused, paths write the orientation error", "[cli][rigid_platform]") {
  const Run pitch = run_cdpr({"point", "--robot", "cogiro", "--at", "0,0,2", "--rpy", "0,90,0"});
  CHECK(pitch.code != 0);
  CHECK_THAT(pitch.err, Contains("pitch = 90 deg must be strictly between -90 and 90 deg"));
  const Run count = run_cdpr({"point", "--robot", "cogiro", "--at", "0,0,2", "--rpy", "1,2"});
  CHECK(count.code != 0);
  CHECK_THAT(count.err, Contains("--rpy"));
  const cdpr::test::TempDir dir;
  const std::string out = (dir.path() / "path").string();
  const Run path = run_cdpr({"study", "path", "--robot", "cogiro", "--from", "-3,0,1", "--to", "3,0,3", "--spacing", "0.5",
                             "--rpy", "0,0,5", "--out", out, "--quiet"});
  REQUIRE(path.code == 0);
  std::ifstream csv(out + "/path.csv");
  std::string header;
  std::getline(csv, header);
  CHECK_THAT(header, Contains(",orientation_error"));
  const auto summary = nlohmann::json::parse(std::ifstream(out + "/summary.json"));
  CHECK(summary["orientation_error"]["max"].get<double>() >= summary["orientation_error"]["min"].get<double>());
}

TEST_CASE("cdpr --version names the version the project declares and the build", "[cli]") {
  const Run run = run_cdpr({"--version"});
  CHECK(run.code == 0);
  const cdpr::engine::VersionInfo& v = cdpr::engine::version_info();
  CHECK_THAT(run.out, Contains("cdpr " + v.version + " (git " + v.commit + "), " + v.compiler + ", " + v.build_type));
  // The version has the form of CMake's project(VERSION), and the build is named.
  CHECK(std::count(v.version.begin(), v.version.end(), '.') == 2);
  CHECK(v.version != "unknown");
  CHECK_FALSE(v.compiler.empty());
  CHECK_FALSE(v.commit.empty());
}

TEST_CASE("every summary.json names the build that wrote it", "[cli]") {
  const cdpr::test::TempDir dir;
  const std::string out = (dir.path() / "path").string();
  REQUIRE(run_cdpr({"study", "path", "--from", "0,0,0.5", "--to", "0.5,0,0.5", "--spacing", "0.25", "--out", out, "--quiet"})
              .code == 0);
  const auto summary = nlohmann::json::parse(std::ifstream(out + "/summary.json"));
  CHECK(summary["cdpr"]["version"] == cdpr::engine::version_info().version);
  CHECK(summary["cdpr"]["commit"] == cdpr::engine::version_info().commit);
  CHECK(summary["cdpr"]["build_type"] == cdpr::engine::version_info().build_type);
}

TEST_CASE("cdpr point --help: the presets from the robot registry, defaults that are the robot's", "[cli]") {
  const Run run = run_cdpr({"point", "--help"});
  REQUIRE(run.code == 0);
  const std::string help = run.out + run.err;
  for (const std::string& name : cdpr::core::preset_names()) CHECK_THAT(help, Contains(name));
  CHECK_THAT(help, Contains("platform mass, kg (default: the robot's"));
  CHECK_THAT(help, Contains("Young's modulus of every cable, Pa (default: the robot's"));
  CHECK_THAT(help, Contains("--law-e2"));
}

TEST_CASE("cdpr study plane --cold-starts: the warm run's statuses, sets and errors", "[cli]") {
  const cdpr::test::TempDir dir;
  const auto summary = [&](const std::string& out, bool cold) {
    std::vector<std::string> args = {"study", "plane", "--robot", "cdpr4", "--joint", "dr", "--n", "41",
                                     "--quiet", "--no-html", "--out", dir.file(out)};
    if (cold) args.push_back("--cold-starts");
    REQUIRE(run_cdpr(args).code == 0);
    std::ifstream in(dir.file(out) + "/summary.json");
    return nlohmann::json::parse(in);
  };
  const auto warm = summary("warm", false), cold = summary("cold", true);
  CHECK(warm["chosen_sets"] == cold["chosen_sets"]);
  CHECK(warm["statuses"] == cold["statuses"]);
  for (const char* key : {"centre_error", "corner_error", "min_error", "max_error", "mean_error"}) {
    INFO(key);
    if (!cold.contains(key) || !cold[key].is_number()) continue;
    CHECK(std::abs(warm[key].get<double>() - cold[key].get<double>()) <= 1e-9);
  }
}
