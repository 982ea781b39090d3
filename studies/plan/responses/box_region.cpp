#include "studies/plan/responses/box_region.hpp"

#include <fmt/format.h>

#include "core/robot/frame.hpp"
#include "studies/plan/plan_section.hpp"
#include "studies/plan/responses/response_context.hpp"

namespace cdpr::studies {

std::optional<core::AxisBox> read_region(const Section& s) {
  const toml::node& region = s.require("region");
  if (region.is_string() && *region.value<std::string>() == "rw_c") return std::nullopt;
  const toml::table* table = region.as_table();
  if (!table) fail(s.source(), region, s.key("region"), "must be \"rw_c\" or a box { min = [x, y, z], max = [x, y, z] }");
  const Section b(s.source(), *table, s.key("region"));
  reject_unknown(s.source(), *table, s.key("region"), {"min", "max"});
  const core::AxisBox box{b.point("min"), b.point("max")};
  if (!((box.max - box.min).minCoeff() > 0.0)) fail(s.source(), region, s.key("region"), "max must exceed min on every axis");
  return box;
}

void require_inside_frame(const core::AxisBox& box, const ResponseCheck& check) {
  const core::Frame frame(check.ctx.robot);
  const auto inside = [&](const core::Vec3& p) {
    return (p.array() >= frame.box_min().array() - 1e-9).all() && (p.array() <= frame.box_max().array() + 1e-9).all();
  };
  if (!inside(box.min) || !inside(box.max)) {
    throw std::invalid_argument(fmt::format("{}: its box is not inside the frame's bounding box [{}, {}] x [{}, {}] x "
                                            "[{}, {}] m", check.what, frame.box_min().x(), frame.box_max().x(),
                                            frame.box_min().y(), frame.box_max().y(), frame.box_min().z(),
                                            frame.box_max().z()));
  }
}

void require_index_fits(const IndexSettings& index, const ResponseCheck& check) {
  check_as(check.what, [&] { validate(index); });
  check.ctx.require_memory(check.what, index_nodes(index));
}

}  // namespace cdpr::studies
