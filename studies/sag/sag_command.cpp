// `cdpr study sag`: where the cables' weight moves the platform (docs/sag.md).
#include <filesystem>
#include <fstream>

#include "studies/output/json_output.hpp"
#include "studies/sag/sag_command.hpp"
#include "studies/sag/sag_study.hpp"

namespace cdpr::studies {

namespace {

class SagStudy : public Study {
 public:
  std::string name() const override { return "sag"; }
  std::string description() const override {
    return "cable sag: CDPR4 (4 mm steel, SR and DR) and CoGiRo (6 mm, SR and DR; SR at 2x and 4x its size), a plane "
           "with straight cables against catenaries, where the weight moves the platform by more than 1 and 5 mm";
  }
  // Every cable in the equilibrium: in a three-cable set a nearly slack cable sags deeply, and
  // the set chosen can differ between the models (--cables best3 shows it).
  core::ModelOptions model_defaults() const override {
    core::ModelOptions model;
    model.cables = core::CableModel::kAll;
    return model;
  }
  std::vector<StudyOption> options() override {
    return {StudyOption::within("--n", "plane grid nodes per side", &settings_.n, 2)};
  }
  std::vector<std::string> fixed_model_flags() const override {
    return {"--robot", "--joint", "--h", "--rp", "--cable-model", "--linear-mass"};
  }
  std::string fixed_reason() const override {
    return "the study runs CDPR4 and CoGiRo with their own cables, straight and as catenaries";
  }
  void validate(const StudyContext& ctx) const override {
    studies::validate(settings_);
    (void)ctx;
  }
  int run(const StudyContext& ctx) override {
    const SagResult result = run_sag(ctx, settings_);
    std::filesystem::create_directories(ctx.out_dir);
    write_summary_json(ctx.out_dir, sag_summary_json(result));
    std::ofstream(ctx.out_dir + "/report.md") << sag_report_markdown(result);
    write_sag_outputs(ctx.out_dir, result);
    return 0;
  }

 private:
  SagSettings settings_;
};

}  // namespace

std::unique_ptr<Study> make_sag_study() { return std::make_unique<SagStudy>(); }

}  // namespace cdpr::studies
