#include "core/support/text_suggestion.hpp"

#include <algorithm>

namespace cdpr::core {

namespace {

// Levenshtein distance.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string nearest_name(const std::string& text, const std::vector<std::string>& allowed) {
  std::string best;
  std::size_t best_distance = 0;
  for (const std::string& name : allowed) {
    const std::size_t d = edit_distance(text, name);
    if (best.empty() || d < best_distance) best = name, best_distance = d;
  }
  const std::size_t limit = std::max<std::size_t>(1, std::max(text.size(), best.size()) / 3);
  return !best.empty() && best_distance <= limit ? best : "";
}

std::string did_you_mean(const std::string& text, const std::vector<std::string>& allowed) {
  const std::string near = nearest_name(text, allowed);
  return near.empty() ? "" : " (did you mean \"" + near + "\"?)";
}

std::string not_one_of(const std::string& text, const std::string& what, const std::vector<std::string>& allowed) {
  std::string choices;
  for (const std::string& name : allowed) choices += (choices.empty() ? "" : ", ") + name;
  return "\"" + text + "\" is not a " + what + did_you_mean(text, allowed) + " (allowed: " + choices + ")";
}

}  // namespace cdpr::core
