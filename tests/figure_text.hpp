#pragma once
// Figures whose text would be clipped: for the tests of every command that writes figures.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace cdpr::test {

// Every title and axis label of the figures' gnuplot scripts under `dir` whose longest line
// would not fit its 1000 x 800 canvas at the scripts' 11 pt sans font (about 7.5 px a
// character): over 100 characters along x, 80 along y. A clipped title is one of these.
inline std::vector<std::string> clipped_figure_texts(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (entry.path().extension() != ".gp") continue;
    std::ifstream in(entry.path());
    for (std::string line; std::getline(in, line);) {
      const std::pair<const char*, int> checks[] = {{"set title \"", 100}, {"set xlabel \"", 100}, {"set ylabel \"", 80}};
      for (const auto& [key, limit] : checks) {
        if (line.rfind(key, 0) != 0) continue;
        const std::string text = line.substr(std::string(key).size(), line.rfind('"') - std::string(key).size());
        std::size_t start = 0;
        while (start <= text.size()) {
          const std::size_t end = std::min(text.find("\\n", start), text.size());
          if (end - start > static_cast<std::size_t>(limit)) out.push_back(entry.path().filename().string() + ": " + text);
          start = end + 2;
        }
      }
    }
  }
  return out;
}

}  // namespace cdpr::test
