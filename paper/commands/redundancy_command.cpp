// `cdpr study redundancy`: the paper's three-cable model against every cable in the
// equilibrium, on CDPR4 with SR, DR, SR* and DR* pulleys.
#include <filesystem>
#include <fstream>

#include "paper/commands/commands.hpp"
#include "paper/redundancy_study.hpp"
#include "studies/output/json_output.hpp"

namespace cdpr::paper {

namespace {

using studies::StudyContext;
using studies::StudyOption;

class RedundancyStudy : public studies::Study {
 public:
  std::string name() const override { return "redundancy"; }
  std::string description() const override {
    return "best3 against all cables in the elastic equilibrium on CDPR4 (SR, DR, SR*, DR*): Fig. 12 plane, R_V, "
           "global index, taut cables";
  }
  std::vector<StudyOption> options() override {
    return {StudyOption::within("--n", "plane grid nodes per side", &settings_.plane_n, 2),
            StudyOption::above("--cell", "R_V cell side, m", &settings_.cell, 0.0),
            StudyOption::within("--points", "grid nodes of the global index", &settings_.index.points, 8)};
  }
  std::vector<std::string> fixed_model_flags() const override { return {"--robot", "--joint", "--h", "--rp", "--cables"}; }
  std::string fixed_reason() const override { return "the study runs CDPR4 with four pulleys and both cable models"; }
  void validate(const StudyContext& ctx) const override { paper::validate(ctx, settings_); }
  int run(const StudyContext& ctx) override {
    const RedundancyResult result = run_redundancy(ctx, settings_);
    std::filesystem::create_directories(ctx.out_dir);
    studies::write_summary_json(ctx.out_dir, redundancy_summary_json(result));
    std::ofstream(ctx.out_dir + "/report.md") << redundancy_report_markdown(result);
    write_redundancy_figures(ctx.out_dir, result);
    return 0;
  }

 private:
  RedundancySettings settings_;
};

}  // namespace

std::unique_ptr<studies::Study> make_redundancy_study() { return std::make_unique<RedundancyStudy>(); }

}  // namespace cdpr::paper
