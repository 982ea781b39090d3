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

StatusCounts status_counts_from_json(const nlohmann::json& json) {
  StatusCounts counts;
  for (const PointStatus s : kPointStatusNames.values()) {
    const std::string name = to_string(s);
    if (json.contains(name)) counts.by_status[static_cast<std::size_t>(s)] = json.at(name).get<std::size_t>();
  }
  if (json.contains(kPushingKey)) counts.pushing = json.at(kPushingKey).get<std::size_t>();
  return counts;
}

nlohmann::json box_json(const std::optional<core::AxisBox>& box) {
  if (!box) return nullptr;
  return {{"min", vec3_json(box->min)}, {"max", vec3_json(box->max)}, {"volume", box->volume()}};
}

std::optional<core::AxisBox> box_from_json(const nlohmann::json& json) {
  if (json.is_null()) return std::nullopt;
  return core::AxisBox{vec3_from_json(json.at("min")), vec3_from_json(json.at("max"))};
}

nlohmann::json vec3_json(const core::Vec3& v) { return {v.x(), v.y(), v.z()}; }

core::Vec3 vec3_from_json(const nlohmann::json& json) {
  return core::Vec3(json.at(0).get<double>(), json.at(1).get<double>(), json.at(2).get<double>());
}

nlohmann::json number_or_null(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); }

double number_or_nan(const nlohmann::json& json) {
  return json.is_null() ? std::numeric_limits<double>::quiet_NaN() : json.get<double>();
}

nlohmann::json optional_json(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json();
}

std::optional<double> optional_from_json(const nlohmann::json& json) {
  if (json.is_null()) return std::nullopt;
  return json.get<double>();
}

void add_orientation_errors(const std::optional<OrientationErrors>& errors, nlohmann::json* summary) {
  if (errors) (*summary)["orientation_error"] = {{"min", errors->min}, {"max", errors->max}, {"mean", errors->mean}};
}

std::optional<OrientationErrors> orientation_errors_from_json(const nlohmann::json& summary) {
  if (!summary.contains("orientation_error")) return std::nullopt;
  const nlohmann::json& j = summary.at("orientation_error");
  return OrientationErrors{j.at("min").get<double>(), j.at("max").get<double>(), j.at("mean").get<double>()};
}

}  // namespace cdpr::studies
