#include "doe/minimum_aberration.hpp"

#include <algorithm>
#include <bitset>
#include <cstdint>
#include <stdexcept>

#include <Eigen/Core>

#include "doe/factor.hpp"
#include "doe/factorial_plan.hpp"

namespace cdpr::doe {
namespace {

// A word over the k factors: bits 0 .. m-1 the base factors, bit m + j generated factor j.
using Word = std::uint32_t;

int length(Word word) { return static_cast<int>(std::bitset<32>(word).count()); }

// The search order of generated columns: by number of base factors, then by mask.
bool column_less(Word a, Word b) {
  const int la = length(a);
  const int lb = length(b);
  return la != lb ? la < lb : a < b;
}

// -1, 0, +1 as a is lexicographically below, equal to, above b.
int compare_patterns(const std::vector<int>& a, const std::vector<int>& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] != b[i]) return a[i] < b[i] ? -1 : 1;
  }
  return 0;
}

// Depth-first search over increasing lists of p generated columns in the 2^m-run plan.
// Adding a column only adds words, so the word length pattern of a partial plan is a
// componentwise lower bound of every completion: a partial plan whose pattern is not
// lexicographically below the best complete plan found so far cannot lead to a strictly
// better one and is cut. Completions are met in lexicographic order, so keeping only
// strict improvements returns the first minimum aberration plan of the tie-break.
class Search {
 public:
  Search(int k, int m, int resolution) : m_(m), p_(k - m), resolution_(resolution) {
    for (Word c = 1; c < (Word{1} << m); ++c) {
      // A column of fewer than resolution - 1 base factors makes a generator word
      // shorter than the resolution.
      if (length(c) >= std::max(2, resolution - 1)) candidates_.push_back(c);
    }
    std::sort(candidates_.begin(), candidates_.end(), column_less);
    chosen_.assign(static_cast<std::size_t>(p_), 0);
    words_.assign(static_cast<std::size_t>(p_) + 1, {});
    words_[0] = {0};  // the identity
    patterns_.assign(static_cast<std::size_t>(p_) + 1,
                     std::vector<int>(static_cast<std::size_t>(k) + 1, 0));
  }

  // True if a plan reaches the resolution; then best() holds its columns.
  bool run() {
    extend(0, 0);
    return found_;
  }
  const std::vector<Word>& best() const { return best_; }

 private:
  void extend(int depth, std::size_t start) {
    const auto d = static_cast<std::size_t>(depth);
    const std::size_t remaining = static_cast<std::size_t>(p_ - depth);
    for (std::size_t i = start; i + remaining <= candidates_.size(); ++i) {
      // The new subgroup: the old words and each of them times the new generator word.
      const Word generator = candidates_[i] | (Word{1} << (m_ + depth));
      std::vector<Word>& next = words_[d + 1];
      next = words_[d];
      std::vector<int>& pattern = patterns_[d + 1];
      pattern = patterns_[d];
      bool reaches = true;
      for (const Word old : words_[d]) {
        const Word word = old ^ generator;
        const int n = length(word);
        if (n < resolution_) {
          reaches = false;
          break;
        }
        ++pattern[static_cast<std::size_t>(n)];
        next.push_back(word);
      }
      if (!reaches) continue;
      if (found_ && compare_patterns(pattern, best_pattern_) >= 0) continue;
      chosen_[d] = candidates_[i];
      if (has_smaller_image(depth)) continue;
      if (depth + 1 == p_) {
        best_ = chosen_;
        best_pattern_ = pattern;
        found_ = true;
      } else {
        extend(depth + 1, i + 1);
      }
    }
  }

  // True if swapping two base factors maps the columns chosen so far to a list that
  // comes earlier in the search order. Such a plan has the same word length pattern as
  // that earlier one and so do all their completions: the first minimum aberration plan
  // is never cut. (Swaps only: every permutation would cut more but cost more.)
  bool has_smaller_image(int depth) const {
    const auto count = static_cast<std::size_t>(depth) + 1;
    std::vector<Word> image(count);
    for (int a = 0; a < m_; ++a) {
      for (int b = a + 1; b < m_; ++b) {
        const Word swap = (Word{1} << a) | (Word{1} << b);
        for (std::size_t t = 0; t < count; ++t) {
          const Word c = chosen_[t];
          image[t] = (((c >> a) ^ (c >> b)) & 1U) ? c ^ swap : c;
        }
        std::sort(image.begin(), image.end(), column_less);
        for (std::size_t t = 0; t < count; ++t) {
          if (image[t] != chosen_[t]) {
            if (column_less(image[t], chosen_[t])) return true;
            break;
          }
        }
      }
    }
    return false;
  }

  int m_;
  int p_;
  int resolution_;
  std::vector<Word> candidates_;
  std::vector<Word> chosen_;
  std::vector<std::vector<Word>> words_;    // per depth: the subgroup, identity first
  std::vector<std::vector<int>> patterns_;  // per depth: words per length 0 .. k
  std::vector<Word> best_;
  std::vector<int> best_pattern_;
  bool found_ = false;
};

std::string generator_text(Word column, std::size_t generated,
                           const std::vector<std::string>& names, bool single_characters) {
  std::string text = names[generated] + "=";
  bool first = true;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!((column >> i) & 1U)) continue;
    if (!first && !single_characters) text += ':';
    text += names[i];
    first = false;
  }
  return text;
}

}  // namespace

std::vector<std::string> minimum_aberration_generators(const std::vector<std::string>& factor_names,
                                                       int resolution) {
  if (factor_names.size() < 2) {
    throw std::invalid_argument("minimum aberration plan needs at least 2 factors, got " +
                                std::to_string(factor_names.size()));
  }
  if (factor_names.size() > kMaxMinimumAberrationFactors) {
    throw std::invalid_argument("minimum aberration plan has " +
                                std::to_string(factor_names.size()) + " factors; at most " +
                                std::to_string(kMaxMinimumAberrationFactors) +
                                " are supported");
  }
  if (resolution < 3) {
    throw std::invalid_argument("minimum aberration plan: resolution " +
                                std::to_string(resolution) + " must be at least 3");
  }
  // The checks, and messages, of FractionalPlan: valid and unique names (a one-run plan).
  const auto k = static_cast<int>(factor_names.size());
  static_cast<void>(FactorialPlan(two_level_factors(factor_names), Eigen::MatrixXi::Zero(1, k)));

  if (resolution > k) return {};  // no word is longer than k
  // m base factors hold at most 2^m - 1 distinct nonzero columns; m = k is the full plan.
  int m = 1;
  while ((1 << m) - 1 < k) ++m;
  for (; m < k; ++m) {
    Search search(k, m, resolution);
    if (!search.run()) continue;
    const bool single_characters =
        std::all_of(factor_names.begin(), factor_names.end(),
                    [](const std::string& name) { return name.size() == 1; });
    std::vector<std::string> generators;
    for (std::size_t j = 0; j < search.best().size(); ++j) {
      generators.push_back(generator_text(search.best()[j], static_cast<std::size_t>(m) + j,
                                          factor_names, single_characters));
    }
    return generators;
  }
  return {};  // not reached: the half fraction with the word of all k factors has resolution k
}

}  // namespace cdpr::doe
