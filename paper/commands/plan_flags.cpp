#include "paper/commands/commands.hpp"

#include "studies/experiment/global_index.hpp"

namespace cdpr::paper {

const std::vector<std::string>& plan_fixed_flags() {
  static const std::vector<std::string> flags = {"--robot", "--joint", "--h", "--rp"};
  return flags;
}

std::string plan_fixed_reason() { return "the plan sets the robot (CDPR4) and its pulleys"; }

std::vector<studies::StudyOption> index_options(std::size_t* points, double* rw_spacing) {
  return {studies::StudyOption::within("--points", "N, points of each global index (a grid in RW_C)", points,
                                       static_cast<double>(studies::kMinIndexPoints)),
          studies::StudyOption::above("--rw-spacing", "grid spacing of the RW_max searches, m", rw_spacing, 0.0)};
}

}  // namespace cdpr::paper
