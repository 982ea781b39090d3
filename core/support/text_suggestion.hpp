#pragma once
// "Did you mean ...?" for a misspelt name among the names allowed.

#include <string>
#include <vector>

namespace cdpr::core {

/// The allowed name nearest to `text` by edit distance, when it is near enough to be a typo
/// (at most a third of the name's length, at least one edit), else "".
std::string nearest_name(const std::string& text, const std::vector<std::string>& allowed);

/// " (did you mean \"NAME\"?)" or "".
std::string did_you_mean(const std::string& text, const std::vector<std::string>& allowed);

/// "\"TEXT\" is not a WHAT (did you mean \"NAME\"?) (allowed: a, b, c)": `text` is none of `allowed`.
std::string not_one_of(const std::string& text, const std::string& what, const std::vector<std::string>& allowed);

}  // namespace cdpr::core
