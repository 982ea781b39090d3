#include "engine/stage_cache.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "engine/build_id.hpp"
#include "engine/checkpoint.hpp"
#include "engine/hash.hpp"

namespace cdpr::engine {

namespace {

constexpr const char* kFormat = "cdpr-stages-1";

// Of the stages' text as nlohmann writes it (sorted keys: the same text for the same stages).
std::string checksum_of(const std::string& stages_text) {
  return fmt::format("{:016x}", fnv1a(stages_text.data(), stages_text.size()));
}

// A text field of an object read from a file, or "" where it is missing or not text (the
// file is then refused for what that field was to show, never by a JSON type error).
std::string text_field(const nlohmann::json& object, const char* name) {
  const auto it = object.find(name);
  return it != object.end() && it->is_string() ? it->get<std::string>() : std::string();
}

// A stored stage computed with `key`, with its result.
bool computed_with(const nlohmann::json& stage, const std::string& key) {
  return stage.is_object() && text_field(stage, "key") == key && stage.contains("result");
}

// The stages of a file, as sealed() wrote them: its format, the build that
// wrote it and the checksum of the stages must all match, or the file is refused.
nlohmann::json read_stages(const std::string& path) {
  std::ifstream in(path);
  nlohmann::json file;
  try {
    file = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    refuse_checkpoint(path, fmt::format("is not valid JSON ({})", e.what()));
  }
  if (!file.is_object()) refuse_checkpoint(path, "is not a JSON object");
  if (text_field(file, "format") != kFormat || !file.contains("stages") || !file["stages"].is_object()) {
    refuse_checkpoint(path, fmt::format("is not a cdpr stage file of format {}", kFormat));
  }
  if (const std::string build = text_field(file, "build"); build != build_description()) {
    refuse_checkpoint(path, fmt::format("was written by another build of cdpr ({}; this one: {})",
                                        build.empty() ? "?" : build, build_description()));
  }
  if (text_field(file, "checksum") != checksum_of(file["stages"].dump())) refuse_checkpoint(path, "is damaged (its checksum differs)");
  return file["stages"];
}

// The stages are serialised once: their text is both checksummed and written.
std::string sealed(const nlohmann::json& stages) {
  const std::string text = stages.dump();
  nlohmann::json head{{"format", kFormat}, {"build", build_description()},
                      {"checksum", checksum_of(text)}};
  std::string out = head.dump();
  out.pop_back();  // the closing brace: the stages go in last
  return out + ",\"stages\":" + text + "}";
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
  if (it == stages_.end() || !computed_with(*it, key)) return std::nullopt;
  return (*it)["result"].dump();
}

std::optional<std::pair<std::string, std::string>> StageCache::find_by_key(const std::string& key) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [name, stage] : stages_.items()) {
    if (computed_with(stage, key)) return std::make_pair(name, stage["result"].dump());
  }
  return std::nullopt;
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
    out << sealed(stages_);
  }
  std::filesystem::rename(temporary, path_);  // atomic: a kill never leaves half a file
  if (after_store_) after_store_();
}

}  // namespace cdpr::engine
