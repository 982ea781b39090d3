#include "engine/stage_cache.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace cdpr::engine {

namespace {

nlohmann::json read_stages(const std::string& path) {
  std::ifstream in(path);
  try {
    nlohmann::json stages = nlohmann::json::parse(in);
    if (!stages.is_object()) throw std::invalid_argument("checkpoint \"" + path + "\" is not a JSON object");
    return stages;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("checkpoint \"" + path + "\" is not valid JSON (" + e.what() +
                                "); delete it or run without --resume");
  }
}

}  // namespace

StageCache::StageCache(std::string path, bool resume) : StageCache(std::move(path), resume, {}) {}

StageCache::StageCache(std::string path, bool resume, const std::vector<std::string>& others) : path_(std::move(path)) {
  if (!resume) return;
  for (const std::string& other : others) {
    if (other == path_ || !std::filesystem::exists(other)) continue;
    const nlohmann::json theirs = read_stages(other);  // kept alive: items() only refers to it
    for (const auto& [name, stage] : theirs.items()) stages_[name] = stage;
  }
  if (!path_.empty() && std::filesystem::exists(path_)) {
    const nlohmann::json mine = read_stages(path_);
    for (const auto& [name, stage] : mine.items()) stages_[name] = stage;
  }
}

std::optional<std::string> StageCache::find(const std::string& name, const std::string& key) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = stages_.find(name);
  if (it == stages_.end() || !it->is_object() || it->value("key", "") != key || !it->contains("result")) {
    return std::nullopt;
  }
  return (*it)["result"].dump();
}

void StageCache::store(const std::string& name, const std::string& key, const std::string& result) {
  nlohmann::json parsed;
  try {
    parsed = nlohmann::json::parse(result);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("stage \"" + name + "\" result is not JSON: " + e.what());
  }
  std::lock_guard<std::mutex> lock(mutex_);
  stages_[name] = {{"key", key}, {"result", std::move(parsed)}};
  if (path_.empty()) return;
  const std::filesystem::path parent = std::filesystem::path(path_).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  const std::string temporary = path_ + ".tmp";
  {
    std::ofstream out(temporary);
    out << stages_.dump();
  }
  std::filesystem::rename(temporary, path_);  // atomic: a kill never leaves half a file
  if (after_store_) after_store_();
}

}  // namespace cdpr::engine
