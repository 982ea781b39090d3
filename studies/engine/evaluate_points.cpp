#include "studies/engine/evaluate_points.hpp"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <memory>
#include <optional>

#include "core/frame.hpp"
#include "core/robot_file.hpp"
#include "studies/engine/checkpoint.hpp"
#include "studies/engine/interruption.hpp"
#include "studies/engine/progress.hpp"

namespace cdpr::studies {

std::size_t StatusCounts::total() const {
  std::size_t n = 0;
  for (std::size_t c : by_status) n += c;
  return n;
}

StatusCounts count_statuses(const std::vector<PointRecord>& records) {
  StatusCounts counts;
  for (const PointRecord& r : records) ++counts.by_status[static_cast<int>(r.status)];
  return counts;
}

std::uint64_t study_key(const core::Robot& robot, const core::EvaluationOptions& options,
                        const std::vector<core::Vec3>& points) {
  const std::string text = fmt::format(
      "{}|exact_dr={}|strict={}|elastic={}|solver={}|tol={}|iters={}|eps={}|paper={}",
      core::robot_to_json(robot), options.model.exact_dr, options.model.strict,
      options.model.elastic, core::to_string(options.solver.kind),
      options.solver.residual_tolerance, options.solver.max_iterations, options.solver.epsilon_p,
      options.solver.max_paper_iterations);
  const std::uint64_t h = fnv1a(text.data(), text.size());
  return fnv1a(points.data(), points.size() * sizeof(core::Vec3), h);
}

std::vector<PointRecord> evaluate_points(const core::Robot& robot,
                                         const std::vector<core::Vec3>& points,
                                         const core::EvaluationOptions& options,
                                         const EngineOptions& engine) {
  if (engine.chunk_size == 0) throw std::invalid_argument("engine chunk size must be > 0");
  if (engine.threads < 0) {
    throw std::invalid_argument(fmt::format("--threads = {} must be >= 1 (or 0 for all cores)",
                                            engine.threads));
  }
  const std::size_t total = points.size();
  const std::size_t chunks = (total + engine.chunk_size - 1) / engine.chunk_size;
  std::optional<tbb::global_control> threads;
  if (engine.threads > 0) {
    threads.emplace(tbb::global_control::max_allowed_parallelism,
                    static_cast<std::size_t>(engine.threads));
  }
  install_interrupt_handlers();

  std::vector<PointRecord> records(total);
  std::vector<char> done(chunks, 0);
  std::unique_ptr<Checkpoint> checkpoint;
  std::size_t resumed = 0;
  if (!engine.checkpoint.empty()) {
    checkpoint = std::make_unique<Checkpoint>(engine.checkpoint,
                                              study_key(robot, options, points), total,
                                              engine.chunk_size, engine.resume);
    for (const auto& [chunk, chunk_records] : checkpoint->finished()) {
      std::copy(chunk_records.begin(), chunk_records.end(),
                records.begin() + static_cast<std::ptrdiff_t>(chunk * engine.chunk_size));
      done[chunk] = 1;
      resumed += chunk_records.size();
    }
  }

  const core::Frame frame(robot);
  Progress progress(engine.label, total, engine.progress);
  progress.resumed(resumed);
  std::atomic<std::size_t> finished_chunks{0};
  std::atomic<std::size_t> evaluated{0};
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, chunks, 1),
      [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t chunk = range.begin(); chunk != range.end(); ++chunk) {
          if (done[chunk] || interrupt_requested()) continue;
          const std::size_t begin = chunk * engine.chunk_size;
          const std::size_t end = std::min(total, begin + engine.chunk_size);
          core::PointResult scratch;  // reused: no allocation per point
          for (std::size_t i = begin; i < end; ++i) {
            if (frame.contains(points[i])) {
              core::evaluate_point(robot, points[i], options, &scratch);
              records[i] = make_record(scratch);
            } else {
              records[i] = outside_frame_record(points[i]);
            }
          }
          if (checkpoint) checkpoint->append(chunk, &records[begin], end - begin);
          progress.advance(end - begin);
          evaluated += end - begin;
          const std::size_t n = ++finished_chunks;
          if (engine.interrupt_after_chunks > 0 && n >= engine.interrupt_after_chunks) {
            request_interrupt();
          }
        }
      },
      tbb::simple_partitioner());

  if (engine.report) *engine.report = {resumed, evaluated.load()};
  if (interrupt_requested()) {
    clear_interrupt();
    throw Interrupted(fmt::format(
        "interrupted: {} finished chunks are kept in {}; run the same command with --resume "
        "to go on",
        finished_chunks.load() + (resumed > 0 ? checkpoint->finished().size() : 0),
        engine.checkpoint.empty() ? "no checkpoint (none was requested)" : engine.checkpoint));
  }
  return records;
}

}  // namespace cdpr::studies
