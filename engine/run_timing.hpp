#pragma once
// Where the wall time of one run goes (--timing): its parts, each timed by a Scope, in the
// order they started and nested as they ran, so that a run's table adds up to its total.

#include <chrono>
#include <mutex>
#include <ostream>
#include <string>
#include <vector>

namespace cdpr::engine {

class RunTiming {
 public:
  struct Part {
    std::string name;
    int depth = 0;       ///< 0: a part of the run itself; 1: of the part above it; ...
    double seconds = 0.0;
  };

  /// Times one part from its construction to its destruction; nothing when `timing` is null.
  class Scope {
   public:
    Scope(RunTiming* timing, std::string name);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    RunTiming* timing_;
    std::size_t slot_ = 0;
    std::chrono::steady_clock::time_point start_;
  };

  std::vector<Part> parts() const;

  /// The table: every part with its seconds and its share of `total_seconds`, indented by
  /// depth; and what no part of depth 0 covers, so that the shares add up to 100 %.
  void print(std::ostream& out, double total_seconds) const;

 private:
  mutable std::mutex mutex_;
  std::vector<Part> parts_;
};

}  // namespace cdpr::engine
