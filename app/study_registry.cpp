#include "app/study_registry.hpp"

#include "paper/commands/commands.hpp"
#include "studies/workspace/workspace_command.hpp"

namespace cdpr::app {

std::vector<std::unique_ptr<studies::Study>> registered_studies() {
  std::vector<std::unique_ptr<studies::Study>> all;
  all.push_back(paper::make_path_study());
  all.push_back(paper::make_plane_study());
  all.push_back(paper::make_volume_study());
  all.push_back(paper::make_section3_study());
  all.push_back(paper::make_redundancy_study());
  all.push_back(studies::make_workspace_study());
  all.push_back(paper::make_doe_study());
  all.push_back(paper::make_optimum_study());
  all.push_back(paper::make_young_study());
  all.push_back(paper::make_paper_study());
  all.push_back(paper::make_conventions_study());
  all.push_back(paper::make_check_study());
  return all;
}

}  // namespace cdpr::app
