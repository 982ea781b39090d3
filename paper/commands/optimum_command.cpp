// `cdpr study optimum`: the index over (r_p, h), lines D_SR and D_DR, optimal pulleys (Fig. 17, Table 3).
#include "paper/commands/commands.hpp"
#include "paper/paper_study.hpp"

namespace cdpr::paper {

namespace {

using studies::StudyContext;
using studies::StudyOption;

class OptimumStudy : public studies::Study {
 public:
  std::string name() const override { return "optimum"; }
  std::string description() const override {
    return "global index over (r_p, h), lines D_SR and D_DR, optimal pulleys (Fig. 17, Table 3)";
  }
  std::vector<StudyOption> options() override {
    std::vector<StudyOption> out = index_options(&settings_.index, &settings_.rw_max);
    out.push_back(StudyOption::within("--n-rp", "r_p values", &settings_.n_rp, 3));
    out.push_back(StudyOption::within("--n-h", "h values", &settings_.n_h, 3));
    out.push_back(locus_option(&settings_.locus));
    return out;
  }
  bool takes_every_cable() const override { return false; }
  std::vector<std::string> fixed_model_flags() const override { return plan_fixed_flags(); }
  std::string fixed_reason() const override { return plan_fixed_reason(); }
  void validate(const StudyContext& ctx) const override { paper::validate(ctx, settings_); }
  int run(const StudyContext& ctx) override {
    run_and_write_optimum(ctx, settings_);
    return 0;
  }

 private:
  OptimumSettings settings_;
};

}  // namespace

std::unique_ptr<studies::Study> make_optimum_study() { return std::make_unique<OptimumStudy>(); }

}  // namespace cdpr::paper
