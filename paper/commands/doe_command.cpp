// `cdpr study doe`: the paper's 2^3 plan on CDPR4 (Table 2, Fig. 15-16).
#include "paper/commands/commands.hpp"
#include "paper/paper_study.hpp"

namespace cdpr::paper {

namespace {

using studies::StudyContext;
using studies::StudyOption;

class DoeStudy : public studies::Study {
 public:
  std::string name() const override { return "doe"; }
  std::string description() const override {
    return "the paper's 2^3 plan on CDPR4: RW_max, RW_C, global index, effects (Table 2, Fig. 15-16)";
  }
  std::vector<StudyOption> options() override {
    return index_options(&settings_.index, &settings_.rw_max);
  }
  bool takes_every_cable() const override { return false; }
  std::vector<std::string> fixed_model_flags() const override { return plan_fixed_flags(); }
  std::string fixed_reason() const override { return plan_fixed_reason(); }
  void validate(const StudyContext& ctx) const override { studies::validate(ctx, settings_); }
  int run(const StudyContext& ctx) override {
    run_and_write_doe(ctx, settings_);
    return 0;
  }

 private:
  studies::ExperimentSettings settings_;
};

}  // namespace

std::unique_ptr<studies::Study> make_doe_study() { return std::make_unique<DoeStudy>(); }

}  // namespace cdpr::paper
