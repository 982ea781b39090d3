// `cdpr study section3`: path, plane and volume for CDPR3/CDPR4 x SR/DR, beside the paper.
#include "paper/commands/commands.hpp"
#include "studies/volume/volume_options.hpp"
#include "paper/paper_study.hpp"

namespace cdpr::paper {

namespace {

using studies::StudyContext;
using studies::StudyOption;

class Section3Study : public studies::Study {
 public:
  std::string name() const override { return "section3"; }
  std::string description() const override {
    return "path, plane and volume for CDPR3/CDPR4 x SR/DR, beside the paper's numbers";
  }
  std::vector<StudyOption> options() override {
    std::vector<StudyOption> out = {StudyOption::above("--spacing", "path point spacing, m", &settings_.path_spacing, 0.0),
                                    StudyOption::plain("--z", "plane height, m", &z_),
                                    StudyOption::within("--n", "plane grid nodes per side", &settings_.plane.n, 2)};
    for (StudyOption& o : studies::volume_options(&settings_.volume, &no_check_, &no_csv_)) out.push_back(o);
    return out;
  }
  bool takes_every_cable() const override { return false; }
  std::vector<std::string> fixed_model_flags() const override { return {"--robot", "--joint"}; }
  std::string fixed_reason() const override { return "the study runs CDPR3 and CDPR4 with SR and DR pulleys"; }
  void validate(const StudyContext& ctx) const override { paper::validate(ctx, settings()); }
  int run(const StudyContext& ctx) override {
    run_and_write_section3(ctx, settings());
    return 0;
  }

 private:
  Section3Settings settings() const {
    Section3Settings s = settings_;
    s.plane.z = z_;
    s.volume = studies::with_switches(s.volume, no_check_, no_csv_);
    return s;
  }

  Section3Settings settings_;
  double z_ = table().plane_z;
  bool no_check_ = false, no_csv_ = false;
};

}  // namespace

std::unique_ptr<studies::Study> make_section3_study() { return std::make_unique<Section3Study>(); }

}  // namespace cdpr::paper
