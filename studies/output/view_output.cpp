#include "studies/output/view_output.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "studies/output/view_assets.hpp"

namespace cdpr::studies {

namespace {

using nlohmann::json;

json vec(const core::Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

json number(double v) { return std::isfinite(v) ? json(v) : json(); }

json pulleys_json(const RobotScene& s) {
  json out = json::array();
  for (const ScenePulley& p : s.pulleys) {
    out.push_back({{"A", vec(p.A)}, {"axis", vec(p.axis)}, {"radius", p.radius},
                   {"H", p.sheave_centre ? vec(*p.sheave_centre) : json()}});
  }
  return out;
}

json cables_json(const RobotScene& s) {
  json out = json::array();
  for (const SceneCable& c : s.cables) {
    json path = json::array();
    for (const core::Vec3& x : c.path) path.push_back(vec(x));
    out.push_back({{"path", path}, {"tension", number(c.tension)}, {"slack", c.slack}});
  }
  return out;
}

json pose_json(const RobotScene& s) {
  const core::Equilibrium& e = s.equilibrium;
  json anchors = json::array();
  for (const core::Vec3& b : s.anchors) anchors.push_back(vec(b));
  return {{"p_des", vec(e.p_des)}, {"p", vec(e.p)}, {"status", core::to_string(e.status)}, {"error", e.error},
          {"orientation_error", e.orientation_error}, {"anchors", anchors}};
}

json field_json(const std::optional<SceneField>& f) {
  if (!f) return json();
  return {{"source", f->source}, {"columns", f->columns}, {"rows", f->rows}, {"rows_in_file", f->rows_in_file}};
}

json scene_json(const RobotScene& s) {
  json boxes = json::array();
  for (const SceneBox& b : s.boxes) boxes.push_back({{"name", b.name}, {"min", vec(b.box.min)}, {"max", vec(b.box.max)}});
  json winches = json::array();
  for (const core::Vec3& c : s.winches) winches.push_back(vec(c));
  return {{"robot", s.robot}, {"max_tension", s.max_tension}, {"frame", {{"min", vec(s.frame_min)}, {"max", vec(s.frame_max)}}},
          {"pulleys", pulleys_json(s)}, {"winches", winches}, {"cables", cables_json(s)}, {"pose", pose_json(s)},
          {"boxes", boxes}, {"field", field_json(s.field)}};
}

// "</" closes a script element: escaped inside the JSON so that no text of a CSV ends it.
std::string script_safe(std::string text) {
  for (std::size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 2)) text.replace(at, 2, "<\\/");
  return text;
}

constexpr const char* kPageStyle = R"css(
html, body { margin: 0; height: 100%; overflow: hidden; font-family: system-ui, sans-serif; }
#view { position: absolute; inset: 0; }
#panel { position: absolute; top: 0.5rem; left: 0.5rem; max-width: 26rem; max-height: 90%; overflow: auto;
         background: rgba(255, 255, 255, 0.92); border: 1px solid #bbb; padding: 0.5rem 0.75rem; font-size: 13px; }
#panel table { border-collapse: collapse; } #panel td { padding: 0 0.4rem; border-bottom: 1px solid #eee; }
#legend { position: absolute; bottom: 0.5rem; left: 0.5rem; background: rgba(255, 255, 255, 0.92);
          border: 1px solid #bbb; padding: 0.4rem 0.6rem; font-size: 12px; }
.bar { display: inline-block; width: 9rem; height: 0.7rem; vertical-align: middle;
       background: linear-gradient(to right, hsl(240, 90%, 45%), hsl(120, 90%, 40%), hsl(0, 90%, 45%)); }
#selftest { display: none; }
)css";

}  // namespace

std::string view_html(const RobotScene& scene) {
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{0}: cdpr view</title>\n"
      "<style>{1}</style>\n<script>{2}</script>\n</head>\n<body>\n<div id=\"view\"></div>\n<div id=\"panel\"></div>\n"
      "<div id=\"legend\"></div>\n<pre id=\"selftest\"></pre>\n"
      "<script id=\"scene-data\" type=\"application/json\">{3}</script>\n<script>{4}</script>\n<script>{5}</script>\n"
      "<script>{6}</script>\n</body>\n</html>\n",
      scene.robot, kPageStyle, view_error_capture_js(), script_safe(scene_json(scene).dump()), three_js(),
      orbit_controls_js(), robot_view_js());
}

void write_view(const std::string& path, const core::EquilibriumModel& model, const core::Vec3& p_des,
                const std::string& field_csv, const std::string& boxes_dir) {
  RobotScene scene = robot_scene(model, p_des, std::nullopt);
  if (!field_csv.empty()) scene.field = read_scene_field(field_csv);
  if (!boxes_dir.empty()) add_study_boxes(boxes_dir, &scene);
  std::ofstream(path) << view_html(scene);
}

void add_study_boxes(const std::string& dir, RobotScene* scene) {
  const std::filesystem::path path = std::filesystem::path(dir) / "summary.json";
  if (!std::filesystem::exists(path)) return;
  json summary;
  try {
    summary = json::parse(std::ifstream(path));
  } catch (const json::exception& e) {
    throw std::invalid_argument(fmt::format("{}: not JSON: {}", path.string(), e.what()));
  }
  for (const char* key : {"rw_max", "rw_c"}) {
    const auto it = summary.find(key);
    if (it == summary.end() || !it->is_object() || !it->contains("min") || !it->contains("max")) continue;
    const auto point = [](const json& v) { return core::Vec3(v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>()); };
    scene->boxes.push_back({key == std::string("rw_max") ? "RW_max" : "RW_C", {point((*it)["min"]), point((*it)["max"])}});
  }
}

}  // namespace cdpr::studies
