// `cdpr study workspace`: the feasible workspace on a grid and RW_max.
#include "studies/workspace/workspace_command.hpp"

#include "studies/workspace/workspace_output.hpp"

namespace cdpr::studies {

namespace {

class WorkspaceStudy : public Study {
 public:
  std::string name() const override { return "workspace"; }
  std::string description() const override {
    return "feasible workspace on a grid and RW_max, the largest feasible box";
  }
  std::vector<StudyOption> options() override {
    return {StudyOption::above("--spacing", "grid spacing, m", &settings_.spacing, 0.0),
            StudyOption::parsed("--shape", "shape of RW_max: free, centred (on the frame's axis) or centred_square",
                                [this](const std::string& text) { settings_.shape = core::parse_box_shape(text); },
                                core::to_string(settings_.shape)),
            rw_search_option(&settings_.search)};
  }
  void validate(const StudyContext& ctx) const override { studies::validate(ctx, settings_); }
  int run(const StudyContext& ctx) override {
    const Workspace ws = compute_workspace(ctx, settings_);
    write_workspace(ctx, ws, workspace_summary_json(ctx.configuration(), ws));
    return 0;
  }

 private:
  WorkspaceSettings settings_;
};

}  // namespace

std::unique_ptr<Study> make_workspace_study() { return std::make_unique<WorkspaceStudy>(); }

}  // namespace cdpr::studies
