#include "studies/plan/responses/settings_json.hpp"

#include "core/support/field_count.hpp"

namespace cdpr::studies {

nlohmann::json json_of(const core::Vec3& point) { return {point.x(), point.y(), point.z()}; }

nlohmann::json json_of(const std::vector<core::Vec3>& points) {
  nlohmann::json out = nlohmann::json::array();
  for (const core::Vec3& p : points) out.push_back(json_of(p));
  return out;
}

static_assert(core::field_count<core::AxisBox>() == 2, "json_of(AxisBox): write every field");
nlohmann::json json_of(const core::AxisBox& box) { return {{"min", json_of(box.min)}, {"max", json_of(box.max)}}; }

static_assert(core::field_count<IndexSettings>() == 4, "json_of(IndexSettings): write every field");
nlohmann::json json_of(const IndexSettings& index) {
  return {{"rule", to_string(index.rule)}, {"points", index.points}, {"cells", index.cells}, {"samples", index.samples}};
}

static_assert(core::field_count<WorkspaceSettings>() == 3, "json_of(WorkspaceSettings): write every field");
nlohmann::json json_of(const WorkspaceSettings& rw_max) {
  return {{"spacing", rw_max.spacing}, {"shape", core::to_string(rw_max.shape)}, {"search", to_string(rw_max.search)}};
}

}  // namespace cdpr::studies
