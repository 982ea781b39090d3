#pragma once
// What every study needs: the robot, the model options, the engine settings, where to write.

#include <nlohmann/json.hpp>
#include <memory>
#include <ostream>
#include <string>

#include "core/point_evaluation.hpp"
#include "studies/engine/evaluate_points.hpp"
#include "studies/engine/interruption.hpp"
#include "studies/stage_cache.hpp"

namespace cdpr::studies {

struct StudyContext {
  core::Robot robot;
  core::EvaluationOptions options;
  EngineOptions engine;
  std::string out_dir;          ///< created if missing
  std::ostream* log = nullptr;  ///< human-readable summary lines (may be null)
  bool verbose_timing = false;  ///< log the time and rate of every evaluation
  std::shared_ptr<StageCache> stages;  ///< finished stages of the whole command (may be null)

  /// Evaluates points with the engine, checkpointed in out_dir/.checkpoint/<name>.bin
  /// (resumed with engine.resume), which is removed once the points are all done.
  std::vector<PointRecord> evaluate(const std::string& name,
                                    const std::vector<core::Vec3>& points) const;
  /// "cdpr4_sr"-style name of the configuration.
  std::string configuration() const;
  /// Key of the model inputs (robot, options) for the stage cache, plus `extra`.
  std::string stage_key(const std::string& extra) const;

  /// The result of stage `name`: from the stage cache when it finished before with the same
  /// inputs, else computed (and stored).
  template <typename Compute>
  nlohmann::json stage(const std::string& name, const std::string& extra_key, Compute compute) const {
    const std::string key = stage_key(extra_key);
    if (stages) {
      if (auto cached = stages->find(name, key)) return *cached;
    }
    nlohmann::json result = compute();
    if (stages) stages->store(name, key, result);
    throw_if_interrupted();  // after the stage is stored: --resume starts with the next one
    return result;
  }
};

/// Writes `json` (pretty) to `path`. @throws std::runtime_error when it cannot.
void write_json(const std::string& path, const nlohmann::json& json);

/// {"converged": n, "over_tension": n, ...} for every status with a non-zero count.
nlohmann::json status_counts_json(const StatusCounts& counts);
StatusCounts status_counts_from_json(const nlohmann::json& json);

}  // namespace cdpr::studies
