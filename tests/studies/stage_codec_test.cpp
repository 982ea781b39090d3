// Every stage-cache codec round-trips its result exactly, and refuses a payload it did not
// write with a clear error rather than reading past it.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "studies/index/global_index.hpp"
#include "studies/path/path_output.hpp"
#include "studies/volume/volume_output.hpp"
#include "studies/workspace/workspace_output.hpp"
#include "tests/studies/study_test_context.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;

TEST_CASE("Stage codecs: path, volume, workspace and global index round-trip", "[studies][cache]") {
  const test::TempDir dir;
  const studies::StudyContext ctx = test::study_context("cdpr4", core::Joint::kSR, dir.path().string());

  const studies::PathSummary path = studies::compute_path(ctx, {core::Vec3(-2.5, 0, 0), core::Vec3(2.5, 0, 5), 0.1}).summary;
  studies::PathSummary path_back;
  studies::decode(studies::encode(path), &path_back);
  CHECK(studies::path_summary_json(path_back) == studies::path_summary_json(path));

  studies::VolumeSettings settings;
  settings.spacing = 0.5;
  settings.limits = {0.15, 0.05, 0.123456789};  // not sorted, not short
  const studies::VolumeSummary volume = studies::compute_volume(ctx, settings).summary;
  studies::VolumeSummary volume_back;
  studies::decode(studies::encode(volume), &volume_back);
  REQUIRE(volume_back.limits.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(volume_back.limits[i].limit == volume.limits[i].limit);
    CHECK(volume_back.limits[i].R_V == volume.limits[i].R_V);
    CHECK(volume_back.limits[i].z_range == volume.limits[i].z_range);
    CHECK(volume_back.convergence->fractions[i] == volume.convergence->fractions[i]);
  }
  CHECK(studies::volume_summary_json(volume_back) == studies::volume_summary_json(volume));

  const studies::Workspace ws = studies::compute_workspace(ctx, {0.5});
  studies::Workspace ws_back;
  studies::decode(studies::encode(ws), &ws_back);
  CHECK(studies::workspace_summary_json("x", ws_back) == studies::workspace_summary_json("x", ws));

  // A box reaching outside the frame, so that some nodes are left out.
  const core::AxisBox box{core::Vec3(-2.0, -2.0, 0.5), core::Vec3(3.0, 2.0, 4.0)};
  for (const studies::IndexSettings& settings :
       {studies::IndexSettings{studies::IndexRule::kGrid, 64}, studies::IndexSettings{studies::IndexRule::kSurrogate, 0, 2, 16}}) {
    const studies::GlobalIndex index = studies::global_index(ctx, box, settings, "index");
    studies::GlobalIndex back;
    studies::decode(studies::encode(index), &back);
    CHECK(back.rule == index.rule);
    CHECK(back.index == index.index);
    CHECK(back.error == index.error);
    CHECK(back.solves == index.solves);
    CHECK(back.set_solves == index.set_solves);
    CHECK(back.feasible == index.feasible);
    CHECK(back.feasible_fraction == index.feasible_fraction);
    CHECK(back.infeasible == index.infeasible);
    CHECK(back.counts.by_status == index.counts.by_status);
  }
}

TEST_CASE("Stage codecs: a payload of another layout is refused, not misread", "[studies][cache]") {
  studies::Workspace ws;
  CHECK_THROWS_AS(studies::decode(R"({"rw_max": null, "statuses": {}})", &ws), nlohmann::json::exception);
  studies::VolumeSummary volume;
  CHECK_THROWS_AS(studies::decode(R"({"configuration": "x"})", &volume), nlohmann::json::exception);
}
