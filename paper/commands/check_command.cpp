// `cdpr check`: the paper's claims of §4-5 at reduced resolution; exit 3 when one fails.
#include "paper/check.hpp"
#include "paper/commands/commands.hpp"
#include "studies/experiment/robot_experiment.hpp"

namespace cdpr::paper {

namespace {

using studies::StudyContext;
using studies::StudyOption;

/// Exit code of a check that ran and found a claim that does not hold.
constexpr int kCheckFailed = 3;

class CheckStudy : public studies::Study {
 public:
  std::string name() const override { return "check"; }
  std::string description() const override {
    return "the paper's qualitative conclusions at reduced resolution; non-zero exit on any failure";
  }
  std::vector<StudyOption> options() override {
    std::vector<StudyOption> out = index_rule_options(&settings_.index);
    out.push_back(shape_option("--rw-shape", &settings_.rw_max.shape));
    out.push_back(studies::rw_search_option(&settings_.rw_max.search));
    out.push_back(locus_option(&settings_.locus));
    out.push_back(StudyOption::plain("--flip-effect",
                                     "negate one effect (e.g. J:r_p) before checking, to see the checks fail",
                                     &settings_.flip_effect));
    return out;
  }
  bool takes_every_cable() const override { return false; }
  std::vector<std::string> fixed_model_flags() const override { return plan_fixed_flags(); }
  core::ModelOptions model_defaults() const override { return paper_model_defaults(); }
  std::string fixed_reason() const override { return plan_fixed_reason(); }
  bool top_level() const override { return true; }
  void validate(const StudyContext& ctx) const override { paper::validate(ctx, settings_); }
  int run(const StudyContext& ctx) override {
    return run_check(ctx, settings_, ctx.log ? *ctx.log : null_) ? 0 : kCheckFailed;
  }

 private:
  CheckSettings settings_;
  std::ostream null_{nullptr};
};

}  // namespace

std::unique_ptr<studies::Study> make_check_study() { return std::make_unique<CheckStudy>(); }

}  // namespace cdpr::paper
