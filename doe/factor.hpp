#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace cdpr::doe {

/// A factor of an experiment: a short name (e.g. "J", "h", "r_p") and its levels,
/// either numeric values or categorical labels, in the order given (level 0 first).
///
/// Coding: level i of L levels has the coded value -1 + 2 i / (L - 1), i.e. -1 and +1
/// for a two-level factor, -1, 0, +1 for three levels.
class Factor {
 public:
  /// A factor with numeric levels (finite, pairwise distinct).
  /// @throws std::invalid_argument on a bad name, fewer than 2 levels, a non-finite or
  ///         repeated level.
  static Factor numeric(std::string name, std::vector<double> levels);

  /// A factor with categorical levels (non-empty, pairwise distinct labels).
  /// @throws std::invalid_argument on a bad name, fewer than 2 levels, an empty or
  ///         repeated label.
  static Factor categorical(std::string name, std::vector<std::string> labels);

  /// Short name used in effect labels; never empty, without whitespace or ":=+-".
  const std::string& name() const { return name_; }
  std::size_t level_count() const { return labels_.size(); }
  bool is_numeric() const { return !values_.empty(); }

  /// Numeric value of level `index`.
  /// @throws std::invalid_argument if the factor is categorical or index is out of range.
  double value(std::size_t index) const;
  /// Label of level `index` (the number printed with 6 significant digits for numeric
  /// levels). @throws std::invalid_argument if index is out of range.
  const std::string& label(std::size_t index) const;
  /// Coded value of level `index` in [-1, +1] (see class comment).
  /// @throws std::invalid_argument if index is out of range.
  double coded(std::size_t index) const;

 private:
  Factor(std::string name, std::vector<double> values, std::vector<std::string> labels);
  void check_index(std::size_t index) const;

  std::string name_;
  std::vector<double> values_;  // empty for a categorical factor
  std::vector<std::string> labels_;
};

/// Two-level numeric factors with levels -1 and +1, one per name: the usual way to
/// declare a 2^k or 2^(k-p) plan in coded units.
/// @throws std::invalid_argument on a bad name.
std::vector<Factor> two_level_factors(const std::vector<std::string>& names);

}  // namespace cdpr::doe
