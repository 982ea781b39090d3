// `cdpr study cogiro`: the paper's questions on CoGiRo (planes, R_V, the 2^3 plan, the (r_p, h) maps).
#include <chrono>

#include "paper/cogiro_output.hpp"
#include "paper/commands/commands.hpp"
#include "studies/text_input.hpp"
#include "studies/volume/volume_options.hpp"

namespace cdpr::paper {

namespace {

using studies::StudyContext;
using studies::StudyOption;

class CogiroStudy : public studies::Study {
 public:
  std::string name() const override { return "cogiro"; }
  std::string description() const override {
    return "the paper's questions on CoGiRo (rigid platform, 8 cables) with SR, DR and no pulleys: planes, R_V, "
           "the 2^3 plan on the position and orientation indices, the (r_p, h) maps and their lines";
  }
  std::vector<StudyOption> options() override {
    std::vector<StudyOption> out = index_options(&settings_.plan.index, &settings_.plan.rw_max);
    out.push_back(StudyOption::parsed(
        "--z", "height of the plane maps, m", [this](const std::string& text) { settings_.plane.z = studies::parse_number(text, "--z"); },
        "2"));
    out.push_back(StudyOption::within("--n", "plane grid nodes per side", &settings_.plane.n, 2));
    for (StudyOption& option : studies::volume_options(&settings_.volume, &no_check_, &no_csv_)) out.push_back(std::move(option));
    out.push_back(StudyOption::within("--orientation-limit", "orientation error limits of R_V, rad (repeat or comma-separate)",
                                      &settings_.volume.orientation_limits, 0.0));
    out.push_back(StudyOption::within("--n-rp", "r_p values of the (r_p, h) maps", &settings_.n_rp, 3));
    out.push_back(StudyOption::within("--n-h", "h values of the (r_p, h) maps", &settings_.n_h, 3));
    out.push_back(StudyOption::plain("--no-search", "no golden-section search for the optimum in the field", &no_search_));
    out.push_back(StudyOption::plain("--quick",
                                     "reduced resolution (replaces --points, --index-cells, --rw-spacing, --n, --cell, "
                                     "--n-rp, --n-h; no search, no convergence check): seconds, for tests",
                                     &settings_.quick));
    return out;
  }
  bool takes_every_cable() const override { return false; }
  std::vector<std::string> fixed_model_flags() const override { return plan_fixed_flags(); }
  std::string fixed_reason() const override { return "the study sets the robot (CoGiRo) and its pulleys"; }
  std::string default_robot() const override { return "cogiro"; }
  void validate(const StudyContext& ctx) const override { paper::validate(ctx, settings()); }
  int run(const StudyContext& ctx) override {
    const auto start = std::chrono::steady_clock::now();
    const CogiroSettings s = settings();
    const CogiroResult result = run_cogiro(ctx, s);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    write_cogiro(ctx, result, s, cogiro_summary_json(result, s, seconds));
    return 0;
  }

 private:
  CogiroSettings settings() const {
    CogiroSettings s = settings_;
    s.volume = studies::with_switches(s.volume, no_check_, no_csv_);
    s.search = !no_search_;
    return s;
  }

  CogiroSettings settings_;
  bool no_check_ = false, no_csv_ = false, no_search_ = false;
};

}  // namespace

std::unique_ptr<studies::Study> make_cogiro_study() { return std::make_unique<CogiroStudy>(); }

}  // namespace cdpr::paper
