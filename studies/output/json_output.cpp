#include "studies/output/json_output.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <utility>

#include "engine/version.hpp"

namespace cdpr::studies {

void write_json(const std::string& path, const nlohmann::json& json) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << json.dump(2) << '\n';
}

nlohmann::json with_build(nlohmann::json summary) {
  summary["cdpr"] = engine::version_json();
  return summary;
}

void write_summary_json(const std::string& dir, nlohmann::json summary) {
  write_json(dir + "/summary.json", with_build(std::move(summary)));
}

nlohmann::json status_counts_json(const StatusCounts& counts) {
  nlohmann::json out = nlohmann::json::object();
  for (const PointStatus s : kPointStatusNames.values()) {
    if (counts.of(s) > 0) out[to_string(s)] = counts.of(s);
  }
  if (counts.pushing > 0) out[kPushingKey] = counts.pushing;
  return out;
}

nlohmann::json box_json(const std::optional<core::AxisBox>& box) {
  if (!box) return nullptr;
  return {{"min", vec3_json(box->min)}, {"max", vec3_json(box->max)}, {"volume", box->volume()}};
}

nlohmann::json vec3_json(const core::Vec3& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json number_or_null(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); }

nlohmann::json optional_json(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json();
}

void add_orientation_errors(const std::optional<OrientationErrors>& errors, nlohmann::json* summary) {
  if (errors) (*summary)["orientation_error"] = {{"min", errors->min}, {"max", errors->max}, {"mean", errors->mean}};
}

}  // namespace cdpr::studies
