// `cdpr study path`: the error along a straight path.
#include "studies/path/path_command.hpp"

#include <fmt/format.h>

#include "core/robot/frame.hpp"
#include "studies/path/path_output.hpp"
#include "studies/text_input.hpp"

namespace cdpr::studies {

namespace {

class PathStudy : public Study {
 public:
  explicit PathStudy(PathStudyHooks hooks) : hooks_(std::move(hooks)) {}
  std::string name() const override { return "path"; }
  std::string description() const override { return "error along a straight path (Fig. 10, 11)"; }
  std::vector<StudyOption> options() override {
    return {StudyOption::plain("--from", "start X,Y,Z (m); default: the robot's path (the paper's)", &from_),
            StudyOption::plain("--to", "end X,Y,Z (m); default: the robot's path (the paper's)", &to_),
            StudyOption::above("--spacing", "path point spacing, m", &spacing_, 0.0)};
  }
  void validate(const StudyContext& ctx) const override { studies::validate(ctx, settings(ctx)); }
  int run(const StudyContext& ctx) override {
    const PathResult result = compute_path(ctx, settings(ctx));
    write_path(ctx, result, hooks_.summary ? hooks_.summary(ctx.robot, result.summary) : path_summary_json(result.summary));
    return 0;
  }

 private:
  // A typed endpoint must be inside the frame; a default one may lie on its walls.
  std::optional<core::Vec3> endpoint(const StudyContext& ctx, const std::string& text, const char* flag) const {
    if (text.empty()) return std::nullopt;
    const core::Vec3 p = parse_point(text, flag);
    try {
      core::Frame(ctx.robot).require(p);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("{} {}: {}", flag, text, e.what()));
    }
    return p;
  }
  PathSettings settings(const StudyContext& ctx) const {
    std::optional<core::Vec3> from = endpoint(ctx, from_, "--from"), to = endpoint(ctx, to_, "--to");
    if (!from || !to) {
      const auto path = hooks_.default_path ? hooks_.default_path(ctx.robot) : std::nullopt;
      if (!path) {
        throw std::invalid_argument(
            fmt::format("robot \"{}\" has no default path: give --from X,Y,Z and --to X,Y,Z", ctx.robot.name));
      }
      if (!from) from = path->first;
      if (!to) to = path->second;
    }
    return {*from, *to, spacing_};
  }

  PathStudyHooks hooks_;
  std::string from_, to_;
  double spacing_ = PathSettings{}.spacing;
};

}  // namespace

std::unique_ptr<Study> make_path_study(PathStudyHooks hooks) { return std::make_unique<PathStudy>(std::move(hooks)); }

}  // namespace cdpr::studies
