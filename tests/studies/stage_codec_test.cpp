// The stage cache's codec (engine/cache_codec.hpp): every result round-trips to the bit; the
// cache holds no public key, so renaming one in summary.json changes no cache; a cached result
// of another format or layout is recomputed, never misread.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/stage_cache.hpp"
#include "studies/index/global_index_codec.hpp"
#include "studies/path/path_codec.hpp"
#include "studies/path/path_output.hpp"
#include "studies/plan/plan_codec.hpp"
#include "studies/volume/volume_codec.hpp"
#include "studies/volume/volume_output.hpp"
#include "studies/workspace/workspace_codec.hpp"
#include "studies/workspace/workspace_output.hpp"
#include "tests/studies/study_test_context.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

namespace {

template <typename T>
T round_trip(const T& value) {
  T back;
  engine::cache_decode(engine::cache_encode(value), &back);
  return back;
}

// Whether the JSON holds an object anywhere (the cache's fields are lists, never keyed).
bool holds_object(const nlohmann::json& j) {
  if (j.is_object()) return true;
  if (!j.is_array()) return false;
  for (const nlohmann::json& element : j) {
    if (holds_object(element)) return true;
  }
  return false;
}

// The cache text's only keys are its format and its fields.
template <typename T>
void check_no_public_key(const T& value) {
  const nlohmann::json j = nlohmann::json::parse(engine::cache_encode(value));
  CHECK(j.size() == 2);
  CHECK(j.at("format") == engine::cache_format<T>());
  CHECK_FALSE(holds_object(j.at("fields")));
}

bool same_bits(double a, double b) { return std::isnan(a) ? std::isnan(b) : a == b; }

}  // namespace

TEST_CASE("Stage codecs: path, volume, workspace, global index and plan values round-trip to the bit",
          "[studies][cache]") {
  const test::TempDir dir;
  const studies::StudyContext ctx = test::study_context("cdpr4", core::Joint::kSR, dir.path().string());

  const studies::PathSummary path = studies::compute_path(ctx, {core::Vec3(-2.5, 0, 0), core::Vec3(2.5, 0, 5), 0.1}).summary;
  CHECK(studies::path_summary_json(round_trip(path)) == studies::path_summary_json(path));
  check_no_public_key(path);

  studies::VolumeSettings settings;
  settings.spacing = 0.5;
  settings.limits = {0.15, 0.05, 0.123456789};  // not sorted, not short
  const studies::VolumeSummary volume = studies::compute_volume(ctx, settings).summary;
  const studies::VolumeSummary volume_back = round_trip(volume);
  REQUIRE(volume_back.limits.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(volume_back.limits[i].limit == volume.limits[i].limit);
    CHECK(volume_back.limits[i].R_V == volume.limits[i].R_V);
    CHECK(volume_back.limits[i].z_range == volume.limits[i].z_range);
    CHECK(volume_back.convergence->fractions[i] == volume.convergence->fractions[i]);
  }
  CHECK(studies::volume_summary_json(volume_back) == studies::volume_summary_json(volume));
  check_no_public_key(volume);

  const studies::Workspace ws = studies::compute_workspace(ctx, {0.5});
  CHECK(studies::workspace_summary_json("x", round_trip(ws)) == studies::workspace_summary_json("x", ws));
  check_no_public_key(ws);

  // A box reaching outside the frame, so that some nodes are left out.
  const core::AxisBox box{core::Vec3(-2.0, -2.0, 0.5), core::Vec3(3.0, 2.0, 4.0)};
  for (const studies::IndexSettings& index_settings :
       {studies::IndexSettings{studies::IndexRule::kGrid, 64}, studies::IndexSettings{studies::IndexRule::kSurrogate, 0, 2, 16}}) {
    const studies::GlobalIndex index = studies::global_index(ctx, box, index_settings, "index");
    const studies::GlobalIndex back = round_trip(index);
    CHECK(back.rule == index.rule);
    CHECK(same_bits(back.index, index.index));
    CHECK(same_bits(back.orientation_index, index.orientation_index));  // NaN for a point mass
    CHECK(same_bits(back.error, index.error));
    CHECK(back.solves == index.solves);
    CHECK(back.set_solves == index.set_solves);
    CHECK(back.feasible == index.feasible);
    CHECK(back.feasible_fraction == index.feasible_fraction);
    CHECK(back.infeasible == index.infeasible);
    CHECK(back.counts.by_status == index.counts.by_status);
    check_no_public_key(index);
  }

  const studies::PlanRunValues values{{0.1, NAN, -INFINITY, 1e-300}, {NAN, 2.5e-9, NAN, NAN}, 7, box};
  const studies::PlanRunValues values_back = round_trip(values);
  REQUIRE(values_back.values.size() == 4);
  for (std::size_t i = 0; i < 4; ++i) {
    CHECK(same_bits(values_back.values[i], values.values[i]));
    CHECK(same_bits(values_back.errors[i], values.errors[i]));
  }
  CHECK(values_back.index_solves == 7);
  CHECK(values_back.rw_max->min == box.min);
  CHECK(values_back.rw_max->max == box.max);
}

TEST_CASE("Stage codecs: a text of another format or layout is stale, never misread", "[studies][cache]") {
  studies::Workspace ws;
  ws.rw_max = core::AxisBox{core::Vec3::Zero(), core::Vec3::Ones()};
  const nlohmann::json good = nlohmann::json::parse(engine::cache_encode(ws));

  // Another version of the same result.
  nlohmann::json older = good;
  older["format"] = "workspace/v0";
  CHECK_THROWS_AS(engine::cache_decode(older.dump(), &ws), engine::StaleCache);
  // The keyed public summary the codecs used to write.
  CHECK_THROWS_AS(engine::cache_decode(studies::workspace_summary_json("x", ws).dump(), &ws), engine::StaleCache);
  // A field missing, one too many, or of another type.
  nlohmann::json shorter = good;
  shorter["fields"].erase(shorter["fields"].size() - 1);
  CHECK_THROWS_AS(engine::cache_decode(shorter.dump(), &ws), engine::StaleCache);
  nlohmann::json longer = good;
  longer["fields"].push_back(1);
  CHECK_THROWS_AS(engine::cache_decode(longer.dump(), &ws), engine::StaleCache);
  nlohmann::json retyped = good;
  retyped["fields"][3] = "many";  // solves
  CHECK_THROWS_AS(engine::cache_decode(retyped.dump(), &ws), engine::StaleCache);
  retyped["fields"][3] = -1;  // a count cannot be negative
  CHECK_THROWS_AS(engine::cache_decode(retyped.dump(), &ws), engine::StaleCache);
  retyped["fields"][3] = 3.5;  // nor a fraction
  CHECK_THROWS_AS(engine::cache_decode(retyped.dump(), &ws), engine::StaleCache);
  // A result of another type under the same stage name.
  studies::GlobalIndex index;
  CHECK_THROWS_AS(engine::cache_decode(good.dump(), &index), engine::StaleCache);
}

TEST_CASE("Stage cache: a stage cached in another format is computed again", "[studies][cache]") {
  const test::TempDir dir;
  studies::StudyContext ctx = test::study_context("cdpr4", core::Joint::kSR, dir.path().string());
  std::ostringstream log;
  ctx.log = &log;
  ctx.stages = std::make_shared<engine::StageCache>("", false);  // in memory
  studies::PlanRunValues cached{{1.0}, {NAN}, 3, std::nullopt};
  nlohmann::json older = nlohmann::json::parse(engine::cache_encode(cached));
  older["format"] = "plan_run_values/v0";
  ctx.stages->store("values", ctx.stage_key("k"), older.dump());

  int computed = 0;
  const std::function<studies::PlanRunValues()> compute = [&] {
    ++computed;
    return studies::PlanRunValues{{2.0}, {NAN}, 5, std::nullopt};
  };
  const studies::PlanRunValues first = ctx.stage<studies::PlanRunValues>("values", "k", compute);
  CHECK(computed == 1);
  CHECK(first.values == std::vector<double>{2.0});
  CHECK_THAT(log.str(), Contains("stage \"values\"") && Contains("computed again"));
  // Stored in this format: read back, not computed.
  const studies::PlanRunValues second = ctx.stage<studies::PlanRunValues>("values", "k", compute);
  CHECK(computed == 1);
  CHECK(second.values == std::vector<double>{2.0});
  CHECK(second.index_solves == 5);
}
