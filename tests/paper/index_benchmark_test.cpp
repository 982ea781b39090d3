// `cdpr bench index`'s fast rule by default: the cogiro study's K where the equilibrium holds
// every cable, the three-cable rule's elsewhere, and a K given on the command line as given.
#include <catch2/catch.hpp>

#include "paper/cogiro_study.hpp"
#include "paper/index_benchmark.hpp"
#include "tests/studies/study_test_context.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;

TEST_CASE("Index benchmark: K = 0 is the studies' K for the robot's equilibrium", "[paper][index]") {
  const test::TempDir dir;
  studies::StudyContext cdpr4 = test::study_context("cdpr4", core::Joint::kSR, dir.path().string());
  CHECK(paper::fast_index_cells(cdpr4, 0) == studies::kFastIndexCells);
  cdpr4.options.model.cables = core::CableModel::kAll;
  CHECK(paper::fast_index_cells(cdpr4, 0) == studies::kEveryCableFastIndexCells);
  const studies::StudyContext cogiro = test::study_context("cogiro", core::Joint::kSR, dir.path().string());
  CHECK(paper::fast_index_cells(cogiro, 0) == studies::kEveryCableFastIndexCells);
  CHECK(paper::CogiroSettings().plan.index.cells == studies::kEveryCableFastIndexCells);
  CHECK(paper::fast_index_cells(cogiro, 4) == 4);
  // K = 8 is the largest lattice within 1/50 of the paper's grid (63^3 nodes)
  const auto nodes = [](int k) { return (2 * k + 1) * (2 * k + 1) * (2 * k + 1); };
  CHECK(50 * nodes(studies::kEveryCableFastIndexCells) <= 63 * 63 * 63);
  CHECK(50 * nodes(studies::kEveryCableFastIndexCells + 2) > 63 * 63 * 63);
}
