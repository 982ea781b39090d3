// `cdpr study conventions`: every combination of the paper's open choices, ranked by the
// distance of its headline numbers to the paper's.
#include "paper/commands/commands.hpp"
#include "paper/conventions.hpp"
#include "paper/conventions_output.hpp"

namespace cdpr::paper {

namespace {

using studies::StudyContext;
using studies::StudyOption;

class ConventionsStudy : public studies::Study {
 public:
  std::string name() const override { return "conventions"; }
  std::string description() const override {
    return "every combination of the paper's open conventions at reduced resolution, ranked by distance to its numbers";
  }
  std::vector<StudyOption> options() override {
    std::vector<StudyOption> out = index_rule_options(&settings_.index);
    for (StudyOption& option : std::vector<StudyOption>{StudyOption::above("--rw-spacing", "grid spacing of the RW_max searches, m", &settings_.rw_spacing, 0.0),
            StudyOption::within("--n-map", "(r_p, h) map values per axis", &settings_.n_map, 3),
            StudyOption::within("--n-e", "values of E", &settings_.n_e, 2),
            StudyOption::within("--plane-n", "Fig. 12 plane grid nodes per side", &settings_.plane_n, 2),
            StudyOption::above("--path-spacing", "Fig. 10-11 path point spacing, m", &settings_.path_spacing, 0.0),
            StudyOption::above("--volume-spacing", "Fig. 13 volume cell size, m", &settings_.volume_spacing, 0.0),
            StudyOption::within("--winch-heights", "heights of the winches' exit points to try, m", &settings_.winch_heights, 0.0),
            studies::rw_search_option(&settings_.rw_search)}) {
      out.push_back(std::move(option));
    }
    return out;
  }
  bool takes_every_cable() const override { return false; }
  std::vector<std::string> fixed_model_flags() const override {
    return {"--robot", "--joint", "--h", "--rp", "--strict", "--tension-at", "--winch-z"};
  }
  std::string fixed_reason() const override { return "the study runs every combination of the conventions itself"; }
  void validate(const StudyContext& ctx) const override { paper::validate(ctx, settings_); }
  int run(const StudyContext& ctx) override {
    write_conventions(ctx, run_conventions(ctx, settings_), settings_);
    return 0;
  }

 private:
  ConventionsSettings settings_;
};

}  // namespace

std::unique_ptr<studies::Study> make_conventions_study() { return std::make_unique<ConventionsStudy>(); }

}  // namespace cdpr::paper
