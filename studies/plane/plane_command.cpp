// `cdpr study plane`: the error and the chosen set over a horizontal plane.
#include "studies/plane/plane_command.hpp"

#include "studies/plane/plane_output.hpp"
#include "studies/text_input.hpp"

namespace cdpr::studies {

namespace {

class PlaneStudy : public Study {
 public:
  explicit PlaneStudy(PlaneStudyHooks hooks) : hooks_(std::move(hooks)) {}
  std::string name() const override { return "plane"; }
  std::string description() const override { return "error and chosen set over a horizontal plane (Fig. 9, 12)"; }
  std::vector<StudyOption> options() override {
    return {StudyOption::parsed(
                "--z", "plane height, m", [this](const std::string& text) { settings_.z = parse_number(text, "--z"); },
                "mid-height of the frame"),
            StudyOption::within("--n", "plane grid nodes per side", &settings_.n, 2)};
  }
  void validate(const StudyContext& ctx) const override { plane_grid(ctx, settings_); }
  int run(const StudyContext& ctx) override {
    const PlaneResult result = compute_plane(ctx, settings_);
    write_plane(ctx, result, hooks_.summary ? hooks_.summary(ctx.robot, result.summary) : plane_summary_json(result.summary));
    return 0;
  }

 private:
  PlaneStudyHooks hooks_;
  PlaneSettings settings_;
};

}  // namespace

std::unique_ptr<Study> make_plane_study(PlaneStudyHooks hooks) { return std::make_unique<PlaneStudy>(std::move(hooks)); }

}  // namespace cdpr::studies
