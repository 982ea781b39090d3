// `cdpr study volume`: error-limited volumes V_L and R_V (Fig. 13, 14).
#include "paper/commands/commands.hpp"
#include "paper/commands/volume_options.hpp"
#include "paper/section3.hpp"
#include "paper/section3_studies.hpp"

namespace cdpr::paper {

namespace {

using studies::StudyContext;

class VolumeStudy : public studies::Study {
 public:
  std::string name() const override { return "volume"; }
  std::string description() const override { return "error-limited volumes V_L and R_V (Fig. 13, 14)"; }
  std::vector<studies::StudyOption> options() override { return volume_options(&settings_, &no_check_, &no_csv_); }
  void validate(const StudyContext& ctx) const override { studies::validate(ctx, settings()); }
  int run(const StudyContext& ctx) override {
    run_volume(ctx, settings());
    return 0;
  }

 private:
  studies::VolumeSettings settings() const { return with_switches(settings_, no_check_, no_csv_); }

  studies::VolumeSettings settings_ = fig13_volume_settings();
  bool no_check_ = false, no_csv_ = false;
};

}  // namespace

std::unique_ptr<studies::Study> make_volume_study() { return std::make_unique<VolumeStudy>(); }

}  // namespace cdpr::paper
