#include "studies/index/global_index.hpp"
#include "studies/index/global_index_codec.hpp"

namespace cdpr::studies {

GlobalIndex global_index(const StudyContext& ctx, const core::AxisBox& box, const IndexSettings& settings,
                         const std::string& name) {
  validate(settings);
  return ctx.stage<GlobalIndex>(name, "global index " + index_key(box, settings), [&] {
    switch (settings.rule) {
      case IndexRule::kGrid: return grid_index(ctx, box, settings.points, name);
      case IndexRule::kSurrogate:
        return every_cable_equilibrium(ctx) ? every_cable_surrogate_index(ctx, box, settings, name)
                                : surrogate_index(ctx, box, settings, name);
    }
    throw std::logic_error("unknown index rule");
  }, StageReuse::kByKey);  // the key is the model's, the box's and the rule's: the name adds nothing
}

}  // namespace cdpr::studies
