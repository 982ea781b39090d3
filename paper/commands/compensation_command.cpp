// `cdpr study compensation`: the standard controller against compensation on CDPR4 (SR*, DR*
// and Table 2's tests), exact, with a correction table and with E unknown in the paper's band.
#include <filesystem>
#include <fstream>

#include "paper/commands/commands.hpp"
#include "paper/compensation_study.hpp"
#include "studies/output/json_output.hpp"

namespace cdpr::paper {

namespace {

using studies::StudyContext;
using studies::StudyOption;

class CompensationStudy : public studies::Study {
 public:
  std::string name() const override { return "compensation"; }
  std::string description() const override {
    return "standard controller against compensated lengths on CDPR4 (SR*, DR*, Table 2's tests): the index over RW_C "
           "exact, with a correction table, with E unknown in the paper's band";
  }
  std::vector<StudyOption> options() override {
    return {StudyOption::within("--points", "grid nodes of every index over RW_C", &settings_.points, 8),
            StudyOption::above("--table-spacing", "correction table's node spacing, m", &settings_.table_spacing, 0.0),
            StudyOption::within("--truth-samples", "E draws of the band (Latin hypercube)", &settings_.truth_samples, 2)};
  }
  std::vector<std::string> fixed_model_flags() const override { return {"--robot", "--joint", "--h", "--rp", "--cables"}; }
  std::string fixed_reason() const override { return "the study runs CDPR4 with the paper's pulleys and its three-cable model"; }
  bool takes_every_cable() const override { return false; }
  core::ModelOptions model_defaults() const override { return paper_model_defaults(); }
  void validate(const StudyContext& ctx) const override { paper::validate(ctx, settings_); }
  int run(const StudyContext& ctx) override {
    const CompensationStudyResult result = run_compensation_study(ctx, settings_);
    std::filesystem::create_directories(ctx.out_dir);
    studies::write_summary_json(ctx.out_dir, compensation_summary_json(result));
    std::ofstream(ctx.out_dir + "/report.md") << compensation_report_markdown(result);
    write_compensation_figures(ctx.out_dir, result);
    return 0;
  }

 private:
  CompensationSettings settings_;
};

}  // namespace

std::unique_ptr<studies::Study> make_compensation_study() { return std::make_unique<CompensationStudy>(); }

}  // namespace cdpr::paper
