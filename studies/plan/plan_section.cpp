#include "studies/plan/plan_section.hpp"

#include <fmt/ranges.h>

#include <algorithm>
#include <stdexcept>

#include "core/support/text_suggestion.hpp"

namespace cdpr::studies {

std::string where(const std::string& source, const toml::source_region& r) {
  return fmt::format("{}:{}:{}", source, r.begin.line, r.begin.column);
}

std::string where(const std::string& source, const toml::node& node) { return where(source, node.source()); }

void fail(const std::string& source, const toml::node& node, const std::string& key, const std::string& message) {
  throw std::invalid_argument(fmt::format("{}: {}: {}", where(source, node), key, message));
}

void reject_unknown(const std::string& source, const toml::table& table, const std::string& section,
                    const std::vector<std::string>& allowed) {
  for (const auto& [key, value] : table) {
    const std::string name(key.str());
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      (void)value;
      throw std::invalid_argument(fmt::format("{}: {}: unknown key{} (allowed: {})", where(source, key.source()),
                                              section.empty() ? name : section + "." + name, core::did_you_mean(name, allowed),
                                              fmt::join(allowed, ", ")));
    }
  }
}

}  // namespace cdpr::studies
