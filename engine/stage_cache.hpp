#pragma once
// Results of finished stages of a long study (a workspace, a global index, a sub-study),
// kept in OUT/.checkpoint/stages.json so that `--resume` skips them. The stage that was
// running when the study stopped resumes from the engine's point checkpoint.
// A result is stored as the JSON text its study's codec wrote; the cache only keeps it. The
// file is sealed: its format, the build that wrote it and a checksum of the stages; a file
// that does not match all three is refused (a flipped digit would otherwise be a result).

#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cdpr::engine {

class StageCache {
 public:
  /// Opens `path`; with `resume` keeps its stages, else starts empty. An empty path keeps
  /// the stages in memory only (a cache for one computation, never written).
  /// @throws std::invalid_argument when the file exists but is not a sealed stage file of
  ///         this build (malformed JSON, another format or build, a checksum that differs).
  StageCache(std::string path, bool resume);
  /// The same, also reading (never writing) the stages of `others` (other ranks' files;
  /// those missing are skipped). The stages of `path` win over theirs.
  StageCache(std::string path, bool resume, const std::vector<std::string>& others);

  /// The stored result (JSON text) of `name` when it was computed with the same `key`.
  std::optional<std::string> find(const std::string& name, const std::string& key) const;
  /// A stage of any name computed with `key` (the first in name order): for stages whose key
  /// names everything their result depends on. Its name and result (JSON text).
  std::optional<std::pair<std::string, std::string>> find_by_key(const std::string& key) const;
  /// Stores a finished stage (`result`: JSON text) and writes the file.
  /// @throws std::invalid_argument when `result` is not JSON (a codec bug).
  void store(const std::string& name, const std::string& key, const std::string& result);
  /// Called after each stage is written (fault injection in the cluster tests).
  void after_store(std::function<void()> hook) { after_store_ = std::move(hook); }

 private:
  std::string path_;
  nlohmann::json stages_ = nlohmann::json::object();
  mutable std::mutex mutex_;
  std::function<void()> after_store_;
};

}  // namespace cdpr::engine
