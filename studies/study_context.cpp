#include "studies/study_context.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <filesystem>

#include "engine/cluster.hpp"
#include "engine/stage_cache.hpp"
#include "studies/evaluation/evaluate_points.hpp"
#include "studies/evaluation/rigid_record.hpp"

namespace cdpr::studies {

StudyContext make_context(const ContextSettings& s) {
  StudyContext ctx;
  ctx.robot = s.robot;
  ctx.options = s.options;
  ctx.engine.threads = s.threads;
  ctx.engine.resume = s.resume;
  ctx.engine.warm_starts = !s.cold_starts;
  ctx.engine.progress = s.progress;
  engine::validate(ctx.engine);
  ctx.verbose_timing = s.verbose_timing;
  if (s.timed) ctx.timing = std::make_shared<engine::RunTiming>();
  ctx.out_dir = s.out_dir;
  ctx.log = s.log;
  ctx.memory_budget = s.memory_budget;
  if (!s.stage_file.empty()) ctx.stages = std::make_shared<engine::StageCache>(s.stage_file, s.resume, s.other_stage_files);
  ctx.cluster = s.cluster;
  return ctx;
}

StudyContext StudyContext::with_robot(core::Robot other) const {
  StudyContext ctx = *this;
  ctx.robot = std::move(other);
  return ctx;
}

StudyContext StudyContext::in(std::string dir) const {
  StudyContext ctx = *this;
  ctx.out_dir = std::move(dir);
  return ctx;
}

namespace {

// Runs `evaluate` with the checkpoint of `name`, logs its rate with --timing, then removes
// the checkpoint.
template <typename Records, typename Evaluate>
Records evaluate_logged(const StudyContext& ctx, const std::string& name, const char* what, Evaluate evaluate) {
  engine::EngineOptions settings = ctx.engine;
  settings.label = name;
  // A context without an output folder (a benchmark) keeps no checkpoint.
  if (!ctx.out_dir.empty()) settings.checkpoint = ctx.out_dir + "/.checkpoint/" + name + ".bin";
  const auto start = std::chrono::steady_clock::now();
  Records records = ctx.timed(fmt::format("{} {} ({})", ctx.configuration(), name, what), [&] {
    return evaluate(settings);
  });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (ctx.log && ctx.verbose_timing) {
    fmt::print(*ctx.log, "  {} {}: {} {} in {:.2f} s, {:.0f} {}/s\n", ctx.configuration(), name, records.size(), what,
               seconds, static_cast<double>(records.size()) / seconds, what);
  }
  if (!settings.checkpoint.empty()) std::filesystem::remove(settings.checkpoint);
  return records;
}

// With ctx.point_cluster, rank r of K evaluates the units [c r / K, c (r + 1) / K) of the c
// units of warm-start tiles (64 items) under its own checkpoint name, and the blocks are gathered
// in rank order as the raw bytes the checkpoints store: the records of one process, whatever K.
// A block starts where a tile starts, so every point starts from the same neighbours whatever K
// (a chunk size that is no multiple of a tile shards in whole chunks instead).
template <typename Record, typename Item, typename EvaluateBlock>
std::vector<Record> evaluate_sharded(const StudyContext& ctx, const std::string& name, const std::vector<Item>& items,
                                     EvaluateBlock evaluate_block) {
  if (!ctx.point_cluster || ctx.point_cluster->single()) return evaluate_block(name, items);
  const engine::Cluster& cluster = *ctx.point_cluster;
  const auto ranks = static_cast<std::size_t>(cluster.size()), rank = static_cast<std::size_t>(cluster.rank());
  // Whole warm-start tiles when the chunks hold whole tiles, else whole chunks.
  const std::size_t n = items.size(), chunk_size = engine::chunk_size(ctx.engine, n);
  const std::size_t unit = chunk_size % engine::kWarmTile == 0 ? engine::kWarmTile : chunk_size;
  const std::size_t units = (n + unit - 1) / unit;
  const std::size_t begin = std::min(n, units * rank / ranks * unit), end = std::min(n, units * (rank + 1) / ranks * unit);
  const std::vector<Item> block(items.begin() + static_cast<std::ptrdiff_t>(begin), items.begin() + static_cast<std::ptrdiff_t>(end));
  std::vector<Record> mine;
  if (!block.empty()) mine = evaluate_block(fmt::format("{}.rank{}of{}", name, rank, ranks), block);
  const std::string bytes(reinterpret_cast<const char*>(mine.data()), mine.size() * sizeof(Record));
  const std::vector<std::string> blocks = cluster.all_gather({bytes}, ranks, "the points of " + name);
  std::vector<Record> out(n);
  std::size_t at = 0;
  for (const std::string& b : blocks) {
    if (b.size() % sizeof(Record) != 0 || at + b.size() / sizeof(Record) > n) {
      throw std::runtime_error(fmt::format("{}: a rank sent {} bytes, not whole records of its block", name, b.size()));
    }
    std::memcpy(static_cast<void*>(out.data() + at), b.data(), b.size());
    at += b.size() / sizeof(Record);
  }
  if (at != n) throw std::runtime_error(fmt::format("{}: the ranks sent {} of {} records", name, at, n));
  return out;
}

}  // namespace

std::vector<PointRecord> StudyContext::evaluate(const std::string& name,
                                                const std::vector<core::Vec3>& points) const {
  return evaluate_sharded<PointRecord>(*this, name, points, [&](const std::string& block_name, const std::vector<core::Vec3>& block) {
    return evaluate_logged<std::vector<PointRecord>>(*this, block_name, "points", [&](const engine::EngineOptions& settings) {
      return evaluate_points(robot, block, options, settings);
    });
  });
}

std::vector<EveryCableRecord> StudyContext::evaluate_every_cable(const std::string& name,
                                                               const std::vector<core::Vec3>& points,
                                                               double neighbour) const {
  return evaluate_sharded<EveryCableRecord>(*this, name, points, [&](const std::string& block_name, const std::vector<core::Vec3>& block) {
    return evaluate_logged<std::vector<EveryCableRecord>>(*this, block_name, "points", [&](const engine::EngineOptions& settings) {
      if (!robot.rigid_platform()) return evaluate_every_cable_points(robot, block, options, settings);
      const std::vector<RigidRecord> rigid = evaluate_rigid(robot, block, {}, options, settings, neighbour);
      std::vector<EveryCableRecord> out;
      out.reserve(rigid.size());
      for (const RigidRecord& r : rigid) out.push_back(r.cables);
      return out;
    });
  });
}

std::vector<SetRecord> StudyContext::evaluate_sets(const std::string& name, const std::vector<SetJob>& jobs) const {
  return evaluate_sharded<SetRecord>(*this, name, jobs, [&](const std::string& block_name, const std::vector<SetJob>& block) {
    return evaluate_logged<std::vector<SetRecord>>(*this, block_name, "set solves", [&](const engine::EngineOptions& settings) {
      return studies::evaluate_sets(robot, block, options, settings);
    });
  });
}

std::string StudyContext::stage_key(const std::string& extra) const {
  // The version names the layout of the stored results and the rules that computed them
  // (8: the every-cable index by a rank-1 lattice rule; 9: warm starts and ties between sets
  // within 1e-9 m; 10: rigid platforms warm-start, the lattice in a boustrophedon order): a
  // cache written by another is never matched.
  constexpr int kStageFormat = 10;
  return fmt::format("v{}|{:016x}|{}{}", kStageFormat, study_key(robot, options, {}), engine.warm_starts ? "" : "cold|",
                     extra);
}

std::string StudyContext::configuration() const {
  return robot.name + "_" + core::to_string(robot.pulley.joint);
}

std::optional<StudyContext::CachedStage> StudyContext::find_stage(const std::string& name, const std::string& key,
                                                                  StageReuse reuse) const {
  if (!stages) return std::nullopt;
  if (std::optional<std::string> own = stages->find(name, key)) return CachedStage{"the stage cache", std::move(*own)};
  if (reuse != StageReuse::kByKey) return std::nullopt;
  std::optional<std::pair<std::string, std::string>> other = stages->find_by_key(key);
  if (!other) return std::nullopt;
  return CachedStage{"stage " + other->first + " (the same key)", std::move(other->second)};
}

void StudyContext::store_stage(const std::string& name, const std::string& key, const std::string& result) const {
  if (stages) stages->store(name, key, result);
}

void StudyContext::unreadable_stage(const std::string& name, const std::string& why) const {
  throw std::invalid_argument(fmt::format(
      "the checkpoint's stage \"{}\" cannot be read ({}): it was written by another version of cdpr; "
      "delete {}/.checkpoint or run without --resume",
      name, why, out_dir));
}

void StudyContext::stale_stage(const std::string& name, const std::string& why) const {
  if (log) fmt::print(*log, "stage \"{}\" of the checkpoint is {}: computed again\n", name, why);
}

void StudyContext::require_memory(const std::string& what, double points) const {
  engine::require_memory(what, points, kBytesPerPoint, memory_budget);
}

}  // namespace cdpr::studies
