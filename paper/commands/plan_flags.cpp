#include "paper/commands/commands.hpp"

#include "studies/experiment/global_index.hpp"

namespace cdpr::paper {

const std::vector<std::string>& plan_fixed_flags() {
  static const std::vector<std::string> flags = {"--robot", "--joint", "--h", "--rp"};
  return flags;
}

std::string plan_fixed_reason() { return "the plan sets the robot (CDPR4) and its pulleys"; }

core::ModelOptions paper_model_defaults() {
  core::ModelOptions options;
  options.strict = true;
  return options;
}

studies::StudyOption locus_option(Locus* locus) {
  return studies::StudyOption::parsed(
      "--locus", "locus of minima the optimum search follows: per_r_p (best h for each r_p) or per_h (best r_p for each h)",
      [locus](const std::string& text) { *locus = parse_locus(text); }, to_string(*locus));
}

studies::StudyOption shape_option(const std::string& flag, core::BoxShape* shape) {
  return studies::StudyOption::parsed(
      flag, "shape of RW_max: free, centred (on the frame's axis) or centred_square",
      [shape](const std::string& text) { *shape = core::parse_box_shape(text); }, core::to_string(*shape));
}

std::vector<studies::StudyOption> index_options(std::size_t* points, double* rw_spacing, core::BoxShape* rw_shape) {
  return {studies::StudyOption::within("--points", "N, points of each global index (a grid in RW_C)", points,
                                       static_cast<double>(studies::kMinIndexPoints)),
          studies::StudyOption::above("--rw-spacing", "grid spacing of the RW_max searches, m", rw_spacing, 0.0),
          shape_option("--rw-shape", rw_shape)};
}

}  // namespace cdpr::paper
