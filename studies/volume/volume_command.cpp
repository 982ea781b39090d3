// `cdpr study volume`: error-limited volumes V_L and R_V.
#include "studies/volume/volume_command.hpp"

#include "studies/volume/volume_options.hpp"
#include "studies/volume/volume_output.hpp"

namespace cdpr::studies {

namespace {

class VolumeStudy : public Study {
 public:
  explicit VolumeStudy(VolumeStudyHooks hooks) : hooks_(std::move(hooks)), settings_(hooks_.defaults) {}
  std::string name() const override { return "volume"; }
  std::string description() const override { return "error-limited volumes V_L and R_V (Fig. 13, 14)"; }
  std::vector<StudyOption> options() override {
    std::vector<StudyOption> out = volume_options(&settings_, &no_check_, &no_csv_);
    out.push_back(StudyOption::within("--orientation-limit",
                                      "rigid platforms: orientation error limits, rad (repeat or comma-separate): V_L "
                                      "and R_V of the orientation error too",
                                      &settings_.orientation_limits, 0.0));
    return out;
  }
  void validate(const StudyContext& ctx) const override { studies::validate(ctx, settings()); }
  int run(const StudyContext& ctx) override {
    const VolumeSettings s = settings();
    const VolumeResult result = compute_volume(ctx, s);
    write_volume(ctx, result, hooks_.summary ? hooks_.summary(ctx.robot, result.summary) : volume_summary_json(result.summary),
                 s.write_csv);
    return 0;
  }

 private:
  VolumeSettings settings() const { return with_switches(settings_, no_check_, no_csv_); }

  VolumeStudyHooks hooks_;
  VolumeSettings settings_;
  bool no_check_ = false, no_csv_ = false;
};

}  // namespace

std::unique_ptr<Study> make_volume_study(VolumeStudyHooks hooks) { return std::make_unique<VolumeStudy>(std::move(hooks)); }

}  // namespace cdpr::studies
