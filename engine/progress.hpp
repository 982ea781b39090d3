#pragma once
// Progress of a long run on stderr (count, rate, ETA), only when stderr is a terminal.

#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace cdpr::engine {

class Progress {
 public:
  /// `enabled` false keeps it silent (use stderr_is_terminal() for the default).
  Progress(std::string label, std::size_t total, bool enabled, std::string unit = "points");
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Records `count` more finished items (thread-safe); redraws at most 4 times a second.
  void advance(std::size_t count);
  /// Items already finished by an earlier run: counted as done, not in the rate.
  void resumed(std::size_t count);

  static bool stderr_is_terminal();

 private:
  void draw(bool final_line);

  std::string label_;
  std::string unit_;
  std::size_t total_;
  std::size_t done_ = 0;
  std::size_t done_at_start_ = 0;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::mutex mutex_;
};

}  // namespace cdpr::engine
