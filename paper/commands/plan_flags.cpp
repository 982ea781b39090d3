#include "paper/commands/commands.hpp"

#include "studies/index/index_settings.hpp"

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

std::vector<studies::StudyOption> index_rule_options(studies::IndexSettings* index) {
  using studies::StudyOption;
  return {StudyOption::parsed(
              "--index-rule",
              "rule of every global index: grid (the paper's N-point mean), surrogate (the mean as an integral, "
              "estimated error), or fast (= surrogate)",
              [index](const std::string& text) { index->rule = studies::parse_index_rule(text); },
              studies::to_string(index->rule)),
          StudyOption::within("--points", "grid rule: N, points of each global index (a grid in RW_C)", &index->points,
                              static_cast<double>(studies::kMinIndexPoints)),
          StudyOption::within("--index-cells",
                              "surrogate rule: K cells per axis ((2K+1)^3 nodes), even; its error compares K/2 (where every cable is "
                              "held: a lattice rule of (2K+1)^3 - 1 points, its error from the even points)",
                              &index->cells, 2, studies::kMaxIndexCells),
          StudyOption::within("--index-samples", "surrogate rule: quasi-random points per cell (not where every cable is held)", &index->samples, 1,
                              studies::kMaxIndexSamples)};
}

std::vector<studies::StudyOption> index_options(studies::IndexSettings* index, studies::WorkspaceSettings* rw_max) {
  std::vector<studies::StudyOption> out = index_rule_options(index);
  out.push_back(studies::StudyOption::above("--rw-spacing", "grid spacing of the RW_max searches, m", &rw_max->spacing, 0.0));
  out.push_back(shape_option("--rw-shape", &rw_max->shape));
  out.push_back(studies::rw_search_option(&rw_max->search));
  return out;
}

}  // namespace cdpr::paper
