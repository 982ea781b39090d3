#include "studies/index/global_index.hpp"

namespace cdpr::studies {

GlobalIndex global_index(const StudyContext& ctx, const core::AxisBox& box, const IndexSettings& settings,
                         const std::string& name) {
  validate(settings);
  if (settings.rule == IndexRule::kSurrogate && ctx.options.model.cables == core::CableModel::kAll) {
    throw std::invalid_argument("the surrogate index interpolates each three-cable set; with --cables all use "
                                "--index-rule grid");
  }
  if (settings.rule == IndexRule::kSurrogate && ctx.robot.rigid_platform()) {
    throw std::invalid_argument("the surrogate index interpolates each three-cable set of a point mass; for a rigid "
                                "platform use --index-rule grid");
  }
  return ctx.stage<GlobalIndex>(name, "global index " + index_key(box, settings), [&] {
    switch (settings.rule) {
      case IndexRule::kGrid: return grid_index(ctx, box, settings.points, name);
      case IndexRule::kSurrogate: return surrogate_index(ctx, box, settings, name);
    }
    throw std::logic_error("unknown index rule");
  });
}

}  // namespace cdpr::studies
