#include "studies/study_context.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "studies/engine/checkpoint.hpp"

namespace cdpr::studies {

std::vector<PointRecord> StudyContext::evaluate(const std::string& name,
                                                const std::vector<core::Vec3>& points) const {
  EngineOptions settings = engine;
  settings.label = name;
  settings.checkpoint = out_dir + "/.checkpoint/" + name + ".bin";
  const auto start = std::chrono::steady_clock::now();
  std::vector<PointRecord> records = evaluate_points(robot, points, options, settings);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (log && verbose_timing) {
    fmt::print(*log, "  {} {}: {} points in {:.2f} s, {:.0f} points/s\n", configuration(), name,
               points.size(), seconds, static_cast<double>(points.size()) / seconds);
  }
  std::filesystem::remove(settings.checkpoint);
  return records;
}

std::string StudyContext::stage_key(const std::string& extra) const {
  const std::vector<core::Vec3> none;
  return fmt::format("{:016x}|{}", study_key(robot, options, none), extra);
}

std::string StudyContext::configuration() const {
  return robot.name + "_" + core::to_string(robot.pulley.joint);
}

void write_json(const std::string& path, const nlohmann::json& json) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << json.dump(2) << '\n';
}

nlohmann::json status_counts_json(const StatusCounts& counts) {
  nlohmann::json out = nlohmann::json::object();
  for (int s = 0; s < kPointStatusCount; ++s) {
    if (counts.by_status[s] > 0) out[to_string(static_cast<PointStatus>(s))] = counts.by_status[s];
  }
  return out;
}

}  // namespace cdpr::studies

namespace cdpr::studies {

StatusCounts status_counts_from_json(const nlohmann::json& json) {
  StatusCounts counts;
  for (int s = 0; s < kPointStatusCount; ++s) {
    const std::string name = to_string(static_cast<PointStatus>(s));
    if (json.contains(name)) counts.by_status[s] = json[name].get<std::size_t>();
  }
  return counts;
}

}  // namespace cdpr::studies
