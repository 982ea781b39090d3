// `cdpr study path`: the error along a straight path, by default the paper's (§3.3.1).
#include <fmt/format.h>

#include "core/frame.hpp"
#include "paper/commands/commands.hpp"
#include "paper/section3_studies.hpp"
#include "studies/text_input.hpp"

namespace cdpr::paper {

namespace {

using studies::StudyContext;
using studies::StudyOption;

class PathStudy : public studies::Study {
 public:
  std::string name() const override { return "path"; }
  std::string description() const override { return "error along a straight path (Fig. 10, 11)"; }
  std::vector<StudyOption> options() override {
    return {StudyOption::plain("--from", "start X,Y,Z (m); default: the paper's path", &from_),
            StudyOption::plain("--to", "end X,Y,Z (m); default: the paper's path", &to_),
            StudyOption::above("--spacing", "path point spacing, m", &spacing_, 0.0)};
  }
  void validate(const StudyContext& ctx) const override { studies::validate(ctx, settings(ctx)); }
  int run(const StudyContext& ctx) override {
    run_path(ctx, settings(ctx));
    return 0;
  }

 private:
  // A typed endpoint must be inside the frame; the paper's may lie on its walls.
  std::optional<core::Vec3> endpoint(const StudyContext& ctx, const std::string& text, const char* flag) const {
    if (text.empty()) return std::nullopt;
    const core::Vec3 p = studies::parse_point(text, flag);
    try {
      core::Frame(ctx.robot).require(p);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("{} {}: {}", flag, text, e.what()));
    }
    return p;
  }
  studies::PathSettings settings(const StudyContext& ctx) const {
    return path_settings(ctx.robot, endpoint(ctx, from_, "--from"), endpoint(ctx, to_, "--to"), spacing_);
  }

  std::string from_, to_;
  double spacing_ = studies::PathSettings{}.spacing;
};

}  // namespace

std::unique_ptr<studies::Study> make_path_study() { return std::make_unique<PathStudy>(); }

}  // namespace cdpr::paper
