// `cdpr study young`: Young's modulus sweep for SR* and DR* (Fig. 18, 19).
#include <fmt/format.h>

#include "paper/commands/commands.hpp"
#include "paper/paper_study.hpp"
#include "studies/text_input.hpp"

namespace cdpr::paper {

namespace {

using studies::StudyContext;
using studies::StudyOption;

class YoungStudy : public studies::Study {
 public:
  std::string name() const override { return "young"; }
  std::string description() const override {
    return "Young's modulus sweep for SR* and DR*: index bands and path crossings (Fig. 18, 19)";
  }
  std::vector<StudyOption> options() override {
    std::vector<StudyOption> out = index_options(&settings_.index, &settings_.rw_max);
    for (StudyOption o : {StudyOption::within("--n-e", fmt::format("values of E from {:g} to {:g} GPa", settings_.e_min / 1e9,
                                                     settings_.e_max / 1e9), &settings_.n_e, 2),
            StudyOption::plain("--sr-star", pulley_help("SR*", settings_.sr), &sr_star_),
            StudyOption::plain("--dr-star", pulley_help("DR*", settings_.dr), &dr_star_)}) {
      out.push_back(o);
    }
    return out;
  }
  bool takes_every_cable() const override { return false; }
  std::vector<std::string> fixed_model_flags() const override { return {"--robot", "--joint", "--h", "--rp", "--E"}; }
  std::string fixed_reason() const override {
    return "the study sweeps E for the pulleys SR* and DR* (--sr-star, --dr-star)";
  }
  void validate(const StudyContext& ctx) const override { paper::validate(ctx, settings()); }
  int run(const StudyContext& ctx) override {
    run_and_write_young(ctx, settings());
    return 0;
  }

 private:
  static std::string pulley_help(const char* name, const core::PulleyDesign& p) {
    return fmt::format("{} pulley H,RP in m (default Table 3: {:g},{:g})", name, p.lever_arm, p.radius);
  }
  static core::PulleyDesign pulley(const std::string& text, core::PulleyDesign fallback, const char* flag) {
    if (text.empty()) return fallback;
    const std::vector<double> v = studies::parse_numbers(text, 2, flag, "H,RP in m (e.g. 0.1077,0.035)");
    return {fallback.joint, v[0], v[1]};
  }
  YoungSettings settings() const {
    YoungSettings s = settings_;
    s.sr = pulley(sr_star_, s.sr, "--sr-star");
    s.dr = pulley(dr_star_, s.dr, "--dr-star");
    return s;
  }

  YoungSettings settings_;
  std::string sr_star_, dr_star_;
};

}  // namespace

std::unique_ptr<studies::Study> make_young_study() { return std::make_unique<YoungStudy>(); }

}  // namespace cdpr::paper
