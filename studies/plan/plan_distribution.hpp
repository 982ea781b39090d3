#pragma once
// A distribution in a plan file: { type = "uniform", low = ..., high = ... } and the other
// types of sensitivity/distribution.hpp, read with the location of every mistake. Factors
// and the truth of the compensated responses share it.

#include <string>

#include "sensitivity/distribution.hpp"

namespace cdpr::studies {

class Section;

/// The distribution table at `key` of `s`. @throws std::invalid_argument, located, for a
///         missing or unknown type, an unknown key of its type, or parameters out of limits.
sensitivity::Distribution read_distribution(const Section& s, const std::string& key);

}  // namespace cdpr::studies
