// `cdpr study robots`: the paper's question on CASPR's spatial robots and the presets.
#include <chrono>

#include "paper/commands/commands.hpp"
#include "paper/robots_study.hpp"

namespace cdpr::paper {

namespace {

using studies::StudyContext;
using studies::StudyOption;

class RobotsStudy : public studies::Study {
 public:
  std::string name() const override { return "robots"; }
  std::string description() const override {
    return "the paper's question on the field's robots (CASPR's spatial models and the presets): position and orientation "
           "indices over each robot's RW_max with SR and DR pulleys, under the controller that fits it";
  }
  std::vector<StudyOption> options() override {
    return {StudyOption::plain("--caspr", "folder of CASPR models, NAME_bodies.xml and NAME_cables.xml (default examples/caspr)",
                               &settings_.caspr_dir),
            StudyOption::within("--rw-nodes", "RW_max grid nodes along each frame's longest side", &settings_.rw_nodes, 3, 200),
            StudyOption::within("--points", "grid index N over each RW_max", &settings_.index_points, 8.0, 1e8),
            StudyOption::within("--plan-min-tension", "the pretensioned controller's lower bound, N", &settings_.min_tension, 0.0),
            StudyOption::above("--pulley-h", "lever arm h of the SR and DR pulleys, m", &settings_.lever_arm, 0.0),
            StudyOption::above("--pulley-rp", "radius r_p of the SR and DR pulleys, m", &settings_.radius, 0.0)};
  }
  std::vector<std::string> fixed_model_flags() const override {
    return {"--robot", "--joint", "--h", "--rp", "--controller", "--min-tension"};
  }
  std::string fixed_reason() const override {
    return "the study sets each robot, its pulleys and the controller that fits it (--pulley-h, --pulley-rp, "
           "--plan-min-tension)";
  }
  int run(const StudyContext& ctx) override {
    const auto start = std::chrono::steady_clock::now();
    const std::vector<RobotRow> rows = run_robots(ctx, settings_);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    write_robots(ctx, rows, settings_, seconds);
    return 0;
  }

 private:
  RobotsSettings settings_;
};

}  // namespace

std::unique_ptr<studies::Study> make_robots_study() { return std::make_unique<RobotsStudy>(); }

}  // namespace cdpr::paper
