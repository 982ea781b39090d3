#pragma once
// A study's options on a CLI11 command. Numbers are taken as text and parsed strictly after
// the command line is read, so that "-3" for a count or "0.1x" for a spacing is refused
// with the flag, the value and the limit, before any work starts.

#include <CLI/CLI.hpp>
#include <deque>
#include <string>
#include <vector>

#include "studies/study.hpp"

namespace cdpr::app {

class StudyOptions {
 public:
  /// Registers `options` on `command`; the object must outlive the parse and apply().
  void add(CLI::App& command, const std::vector<studies::StudyOption>& options);
  /// Parses the numbers the user gave, checks their limits and stores them in the targets.
  /// @throws std::invalid_argument naming the flag, the value and the limit.
  void apply(const CLI::App& command) const;

 private:
  struct Pending {
    studies::StudyOption option;
    std::string* text = nullptr;                 ///< a number's text
    std::vector<std::string>* list = nullptr;    ///< a list's items
  };
  std::deque<std::string> texts_;
  std::deque<std::vector<std::string>> lists_;
  std::vector<Pending> pending_;
};

}  // namespace cdpr::app
