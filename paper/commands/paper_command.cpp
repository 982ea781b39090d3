// `cdpr study paper`: every study of the paper, all figures, report.md.
#include "paper/commands/commands.hpp"
#include "studies/volume/volume_options.hpp"
#include "paper/paper_study.hpp"

namespace cdpr::paper {

namespace {

using studies::StudyContext;
using studies::StudyOption;

class PaperStudy : public studies::Study {
 public:
  std::string name() const override { return "paper"; }
  std::string description() const override {
    return "every study of the paper at its resolution, all figures, report.md beside the paper";
  }
  std::vector<StudyOption> options() override {
    std::vector<StudyOption> out = {
        StudyOption::plain("--quick", "reduced resolution (N = 8000, RW_max grid 0.1 m): under a minute", &settings_.quick),
        studies::no_volume_csv_option(&no_csv_), studies::volume_rule_option(&settings_.volume_rule),
        shape_option("--rw-shape", &settings_.rw_shape), studies::rw_search_option(&settings_.rw_search),
        locus_option(&settings_.locus)};
    for (StudyOption& option : index_rule_options(&settings_.index)) {
      if (option.flag != "--points") out.push_back(std::move(option));
    }
    // The resolution sets N unless it is given (the tests' sanitized builds take a smaller one).
    out.push_back(StudyOption::within("--points",
                                      "grid rule: N, points of each global index (default 250000, 8000 with --quick)",
                                      &settings_.points, static_cast<double>(studies::kMinIndexPoints)));
    return out;
  }
  bool takes_every_cable() const override { return false; }
  std::vector<std::string> fixed_model_flags() const override { return plan_fixed_flags(); }
  core::ModelOptions model_defaults() const override { return paper_model_defaults(); }
  std::string fixed_reason() const override { return plan_fixed_reason(); }
  std::string default_out() const override { return "out"; }
  void validate(const StudyContext& ctx) const override { paper::validate(ctx, settings()); }
  int run(const StudyContext& ctx) override {
    run_paper_study(ctx, settings());
    return 0;
  }

 private:
  PaperStudySettings settings() const {
    PaperStudySettings s = settings_;
    s.volume_csv = !no_csv_;
    return s;
  }

  PaperStudySettings settings_;
  bool no_csv_ = false;
};

}  // namespace

std::unique_ptr<studies::Study> make_paper_study() { return std::make_unique<PaperStudy>(); }

}  // namespace cdpr::paper
