#include "engine/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace cdpr::engine {

Progress::Progress(std::string label, std::size_t total, bool enabled, std::string unit)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(total),
      enabled_(enabled),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

Progress::~Progress() {
  if (enabled_ && done_ > done_at_start_) draw(true);
}

bool Progress::stderr_is_terminal() { return isatty(fileno(stderr)) == 1; }

void Progress::resumed(std::size_t count) {
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += count;
  done_at_start_ = done_;
}

void Progress::advance(std::size_t count) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += count;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ > std::chrono::milliseconds(250) || done_ == total_) {
    last_draw_ = now;
    draw(false);
  }
}

void Progress::draw(bool final_line) {
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = seconds > 0 ? static_cast<double>(done_ - done_at_start_) / seconds : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0.0;
  std::fprintf(stderr, "\r%s: %zu/%zu %s, %.0f %s/s, ETA %.0f s   ", label_.c_str(), done_,
               total_, unit_.c_str(), rate, unit_.c_str(), eta);
  if (final_line) std::fputc('\n', stderr);
  std::fflush(stderr);
}

}  // namespace cdpr::engine
