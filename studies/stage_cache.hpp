#pragma once
// Results of finished stages of a long study (a workspace, a global index, a sub-study),
// kept in OUT/.checkpoint/stages.json so that `--resume` skips them. The stage that was
// running when the study stopped resumes from the engine's point checkpoint.

#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace cdpr::studies {

class StageCache {
 public:
  /// Opens `path`; with `resume` keeps its stages, else starts empty.
  /// @throws std::invalid_argument when the file exists but is not valid JSON.
  StageCache(std::string path, bool resume);

  /// The stored result of `name` when it was computed with the same `key`.
  std::optional<nlohmann::json> find(const std::string& name, const std::string& key) const;
  /// Stores a finished stage and writes the file.
  void store(const std::string& name, const std::string& key, const nlohmann::json& result);

 private:
  std::string path_;
  nlohmann::json stages_ = nlohmann::json::object();
  mutable std::mutex mutex_;
};

}  // namespace cdpr::studies
