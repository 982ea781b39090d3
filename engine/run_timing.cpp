#include "engine/run_timing.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

namespace cdpr::engine {

namespace {

// The nesting of the scopes open on this thread (a part timed inside another is its child).
thread_local int open_scopes = 0;

}  // namespace

RunTiming::Scope::Scope(RunTiming* timing, std::string name) : timing_(timing), start_(std::chrono::steady_clock::now()) {
  if (timing_ == nullptr) return;
  const std::lock_guard<std::mutex> lock(timing_->mutex_);
  slot_ = timing_->parts_.size();
  timing_->parts_.push_back({std::move(name), open_scopes, 0.0});
  ++open_scopes;
}

RunTiming::Scope::~Scope() {
  if (timing_ == nullptr) return;
  --open_scopes;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::lock_guard<std::mutex> lock(timing_->mutex_);
  timing_->parts_[slot_].seconds = seconds;
}

std::vector<RunTiming::Part> RunTiming::parts() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return parts_;
}

void RunTiming::print(std::ostream& out, double total_seconds) const {
  const std::vector<Part> all = parts();
  double covered = 0.0;
  fmt::print(out, "timing of the whole run, {:.2f} s (a part's own parts are indented under it):\n", total_seconds);
  for (const Part& p : all) {
    if (p.depth == 0) covered += p.seconds;
    fmt::print(out, "  {:>8.3f} s {:>6.1f} %  {}{}\n", p.seconds, 100.0 * p.seconds / total_seconds, std::string(2 * p.depth, ' '),
               p.name);
  }
  const double rest = total_seconds - covered;
  fmt::print(out, "  {:>8.3f} s {:>6.1f} %  the rest (setup, parsing, what no part above covers)\n", rest,
             100.0 * rest / total_seconds);
}

}  // namespace cdpr::engine
