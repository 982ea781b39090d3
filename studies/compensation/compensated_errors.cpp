#include "studies/compensation/compensated_errors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "engine/chunked_evaluation.hpp"
#include "studies/compensation/command_execution.hpp"
#include "studies/compensation/correction_table.hpp"

namespace cdpr::studies {

namespace {

struct CommandRecord {
  double lengths[kMaxTableCables];
  std::int32_t set[3];
  std::int32_t three_cables;
  std::int32_t commanded;
  std::int32_t padding;
};

struct OutcomeRecord {
  double error;
  double orientation_error;
  std::int32_t feasible;
  std::int32_t padding;
};

CommandRecord command_record(const core::Robot& model, const core::Vec3& p, const core::EvaluationOptions& options) {
  CommandRecord r{};
  LengthCommand c;
  r.commanded = compensated_command(model, p, options, &c) ? 1 : 0;
  if (!r.commanded) return r;
  std::copy(c.lengths.begin(), c.lengths.end(), std::begin(r.lengths));
  r.three_cables = c.three_cables ? 1 : 0;
  for (int k = 0; k < 3; ++k) r.set[k] = c.set[k];
  return r;
}

LengthCommand as_command(const CommandRecord& r, int cables) {
  LengthCommand c{std::vector<double>(r.lengths, r.lengths + cables), r.three_cables != 0, {r.set[0], r.set[1], r.set[2]}, {}};
  return c;
}

}  // namespace

CompensatedErrors compensated_errors(const core::Robot& model, const std::vector<core::Robot>& truths,
                                     const std::vector<core::Vec3>& poses, const core::EvaluationOptions& options,
                                     const engine::EngineOptions& engine) {
  if (model.cable_count() > kMaxTableCables) {
    throw std::invalid_argument(fmt::format("compensated errors take at most {} cables; the robot has {}", kMaxTableCables,
                                            model.cable_count()));
  }
  engine::EngineOptions e = engine;
  e.checkpoint.clear();
  e.label = "compensated commands";
  const std::vector<CommandRecord> commands = engine::evaluate_chunks<CommandRecord>(
      poses.size(), 0, e, [&](std::size_t begin, std::size_t end, CommandRecord* out) {
        for (std::size_t i = begin; i < end; ++i) out[i - begin] = command_record(model, poses[i], options);
      });
  e.label = "compensated errors";
  const std::vector<OutcomeRecord> outcomes = engine::evaluate_chunks<OutcomeRecord>(
      truths.size() * poses.size(), 0, e, [&](std::size_t begin, std::size_t end, OutcomeRecord* out) {
        for (std::size_t n = begin; n < end; ++n) {
          const std::size_t pose = n % poses.size();
          OutcomeRecord& o = out[n - begin];
          o = OutcomeRecord{};
          if (!commands[pose].commanded) continue;
          const ExecutedCommand x = execute_command(truths[n / poses.size()], poses[pose],
                                                    as_command(commands[pose], model.cable_count()), options);
          o = OutcomeRecord{x.error, x.orientation_error, x.feasible() ? 1 : 0, 0};
        }
      });
  CompensatedErrors out;
  out.pairs = outcomes.size();
  double sum = 0.0, orientation_sum = 0.0;
  for (const OutcomeRecord& o : outcomes) {
    if (!o.feasible) {
      ++out.failures;
      continue;
    }
    sum += o.error;
    orientation_sum += o.orientation_error;
    out.max_error = std::max(out.max_error, o.error);
  }
  const std::size_t feasible = out.pairs - out.failures;
  out.mean_error = feasible ? sum / static_cast<double>(feasible) : std::numeric_limits<double>::quiet_NaN();
  out.mean_orientation_error = feasible ? orientation_sum / static_cast<double>(feasible) : std::numeric_limits<double>::quiet_NaN();
  return out;
}

void log_failures(std::ostream* log, const std::string& what, const CompensatedErrors& e) {
  if (e.failures == 0 || log == nullptr) return;
  fmt::print(*log, "{}: {} of {} (truth, pose) pairs without a feasible compensated equilibrium, not averaged\n", what,
             e.failures, e.pairs);
}

}  // namespace cdpr::studies
