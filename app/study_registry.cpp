#include "app/study_registry.hpp"

#include "paper/commands/commands.hpp"
#include "paper/paper_values.hpp"
#include "paper/section3.hpp"
#include "paper/section3_studies.hpp"
#include "studies/path/path_command.hpp"
#include "studies/plane/plane_command.hpp"
#include "studies/sag/sag_command.hpp"
#include "studies/volume/volume_command.hpp"
#include "studies/workspace/workspace_command.hpp"

namespace cdpr::app {

namespace {

// The generic studies of §3 with the paper's defaults and its numbers beside ours.
std::unique_ptr<studies::Study> path_study() {
  return studies::make_path_study(
      {[](const core::Robot& robot) { return paper::table().path(robot.name); }, &paper::path_json});
}
std::unique_ptr<studies::Study> plane_study() { return studies::make_plane_study({&paper::plane_json}); }
std::unique_ptr<studies::Study> volume_study() {
  return studies::make_volume_study({paper::fig13_volume_settings(), &paper::volume_json});
}

}  // namespace

std::vector<std::unique_ptr<studies::Study>> registered_studies() {
  std::vector<std::unique_ptr<studies::Study>> all;
  all.push_back(path_study());
  all.push_back(plane_study());
  all.push_back(volume_study());
  all.push_back(paper::make_section3_study());
  all.push_back(paper::make_redundancy_study());
  all.push_back(paper::make_compensation_study());
  all.push_back(paper::make_cogiro_study());
  all.push_back(paper::make_robots_study());
  all.push_back(studies::make_workspace_study());
  all.push_back(studies::make_sag_study());
  all.push_back(paper::make_doe_study());
  all.push_back(paper::make_optimum_study());
  all.push_back(paper::make_young_study());
  all.push_back(paper::make_paper_study());
  all.push_back(paper::make_conventions_study());
  all.push_back(paper::make_check_study());
  return all;
}

}  // namespace cdpr::app
