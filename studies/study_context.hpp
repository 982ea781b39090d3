#pragma once
// What every study needs: the robot, the model options, the engine settings, where to write,
// and the stage cache of the whole command.

#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "core/three_cable/point_evaluation.hpp"
#include "engine/cache_codec.hpp"
#include "engine/engine_options.hpp"
#include "engine/interruption.hpp"
#include "engine/memory_budget.hpp"
#include "engine/run_timing.hpp"
#include "studies/evaluation/every_cable_record.hpp"
#include "studies/evaluation/point_record.hpp"
#include "studies/evaluation/set_record.hpp"
#include "studies/evaluation/warm_chain.hpp"

namespace cdpr::engine {
class Cluster;
class StageCache;
}  // namespace cdpr::engine

namespace cdpr::studies {

/// Where a stage's result may come from besides a computation.
enum class StageReuse {
  kByName,  ///< a stage of its own name (its key may leave out what the name stands for)
  kByKey,   ///< a stage of any name with its key: the key names everything the result depends on
};

/// Bytes a study holds per evaluated point: the point and its record.
constexpr double kBytesPerPoint = sizeof(core::Vec3) + sizeof(PointRecord);

struct StudyContext {
  core::Robot robot;
  core::EvaluationOptions options;
  engine::EngineOptions engine;
  std::string out_dir;          ///< created by the writers if missing
  std::ostream* log = nullptr;  ///< human-readable summary lines (may be null)
  bool verbose_timing = false;  ///< log the time and rate of every evaluation
  double memory_budget = engine::kDefaultMemoryBudget;  ///< bytes, per point set
  std::shared_ptr<engine::StageCache> stages;  ///< finished stages of the whole command (may be null)
  /// Where the run's wall time goes (--timing); null: nothing is timed.
  std::shared_ptr<engine::RunTiming> timing;
  /// The ranks sharing the command's work items (studies/sharded_stages.hpp); null: this
  /// process alone.
  std::shared_ptr<const engine::Cluster> cluster;
  /// The ranks sharing the points of every evaluation (when a plan has fewer runs than
  /// ranks, each run is the work of all of them); null: this process evaluates them all.
  std::shared_ptr<const engine::Cluster> point_cluster;

  /// f(), timed as the part `name` of the run when it is timed (--timing).
  template <typename F>
  decltype(auto) timed(const std::string& name, F&& f) const {
    const engine::RunTiming::Scope scope(timing.get(), name);
    return f();
  }

  /// The same context for another robot.
  StudyContext with_robot(core::Robot other) const;
  /// The same context writing into `dir`.
  StudyContext in(std::string dir) const;

  /// Evaluates points with the engine, checkpointed in out_dir/.checkpoint/<name>.bin
  /// (resumed with engine.resume), which is removed once the points are all done. With a
  /// point_cluster each rank evaluates a contiguous block (<name>.rank<r>of<K>.bin) and every
  /// rank receives every record: a collective call.
  std::vector<PointRecord> evaluate(const std::string& name,
                                    const std::vector<core::Vec3>& points) const;
  /// Every pose under the every-cable equilibrium (a rigid platform's, or the all-cable
  /// model's for a point mass) with every cable's tension, checkpointed like evaluate().
  /// A rigid platform's points start from the one before within `neighbour` m (warm_chain.hpp).
  std::vector<EveryCableRecord> evaluate_every_cable(const std::string& name, const std::vector<core::Vec3>& points,
                                                     double neighbour = kWarmNeighbour) const;
  /// Solves (pose, set) pairs with the engine, checkpointed like evaluate().
  std::vector<SetRecord> evaluate_sets(const std::string& name, const std::vector<SetJob>& jobs) const;
  /// "cdpr4_sr"-style name of the configuration.
  std::string configuration() const;
  /// Key of the model inputs (robot, options) for the stage cache, plus `extra`.
  std::string stage_key(const std::string& extra) const;
  /// @throws std::invalid_argument when `points` points would exceed the memory budget.
  void require_memory(const std::string& what, double points) const;

  /// The result of stage `name`: from the stage cache when it finished before with the same
  /// inputs in the same format (under its own name, or with StageReuse::kByKey under any), else
  /// computed (and stored). Result needs its field list, engine::CacheFields<Result> (its
  /// *_codec.hpp, included by the caller).
  template <typename Result, typename Compute>
  Result stage(const std::string& name, const std::string& extra_key, Compute compute,
               StageReuse reuse = StageReuse::kByName) const {
    const std::string key = stage_key(extra_key);
    Result result;
    if (const std::optional<CachedStage> cached = find_stage(name, key, reuse)) {
      try {
        const engine::RunTiming::Scope reused(timing.get(), "stage " + name + ", reused from " + cached->from);
        engine::cache_decode(cached->result, &result);
        return result;
      } catch (const engine::StaleCache& e) {
        stale_stage(name, e.what());  // written by another format: computed again below
      } catch (const std::exception& e) {
        unreadable_stage(name, e.what());
      }
    }
    result = timed("stage " + name, compute);
    store_stage(name, key, engine::cache_encode(result));
    engine::throw_if_interrupted();  // after the stage is stored: --resume starts with the next one
    return result;
  }

 private:
  struct CachedStage {
    std::string from;    ///< "the stage cache", or the stage of another name it was found as
    std::string result;  ///< JSON text
  };
  std::optional<CachedStage> find_stage(const std::string& name, const std::string& key, StageReuse reuse) const;
  void store_stage(const std::string& name, const std::string& key, const std::string& result) const;
  [[noreturn]] void unreadable_stage(const std::string& name, const std::string& why) const;
  void stale_stage(const std::string& name, const std::string& why) const;
};

/// The equilibrium of ctx's robot holds every cable (a rigid platform, or --cables all): no
/// three-cable set is chosen.
inline bool every_cable_equilibrium(const StudyContext& ctx) {
  return core::every_cable_equilibrium(ctx.robot, ctx.options.model);
}

/// What a command says about a run, from which make_context builds its StudyContext.
struct ContextSettings {
  core::Robot robot;
  core::EvaluationOptions options;
  int threads = 0;  ///< 0: all cores
  bool resume = false;
  bool cold_starts = false;  ///< every point solved from p_des (--cold-starts), not from its neighbour
  bool progress = false;        ///< a progress line on stderr
  bool verbose_timing = false;  ///< log the time and rate of every evaluation
  bool timed = false;  ///< time the run's parts (StudyContext::timing, --timing)
  std::string out_dir;          ///< "" for none: no checkpoints
  std::ostream* log = nullptr;
  double memory_budget = engine::kDefaultMemoryBudget;  ///< bytes, per point set
  /// The file this process keeps its finished stages in ("" for no stage cache), and the
  /// other ranks' files it reads on --resume.
  std::string stage_file;
  std::vector<std::string> other_stage_files;
  std::shared_ptr<const engine::Cluster> cluster;  ///< null: this process alone
};

/// The context of a run: every command (the study commands, `cdpr run`, Python, the
/// benchmarks) builds its context here. @throws std::invalid_argument for bad engine settings.
StudyContext make_context(const ContextSettings& settings);

}  // namespace cdpr::studies
