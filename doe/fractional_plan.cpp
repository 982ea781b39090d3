#include "doe/fractional_plan.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace cdpr::doe {
namespace {

std::string strip_spaces(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c != ' ' && c != '\t') out += c;
  }
  return out;
}

std::size_t find_factor(const std::vector<Factor>& factors, const std::string& name,
                        const std::string& generator) {
  for (std::size_t i = 0; i < factors.size(); ++i) {
    if (factors[i].name() == name) return i;
  }
  throw std::invalid_argument("generator '" + generator + "' names unknown factor '" + name +
                              "'");
}

// Splits "ABC" into the longest factor names matching from the left, or "J:h" at ':'.
std::vector<std::size_t> parse_word(const std::string& word, const std::vector<Factor>& factors,
                                    const std::string& generator) {
  std::vector<std::size_t> indices;
  if (word.find(':') != std::string::npos) {
    std::size_t start = 0;
    while (true) {
      const std::size_t stop = word.find(':', start);
      indices.push_back(find_factor(factors, word.substr(start, stop - start), generator));
      if (stop == std::string::npos) break;
      start = stop + 1;
    }
    return indices;
  }
  std::size_t pos = 0;
  while (pos < word.size()) {
    std::size_t best = factors.size();
    std::size_t best_length = 0;
    for (std::size_t i = 0; i < factors.size(); ++i) {
      const std::string& name = factors[i].name();
      if (name.size() > best_length && word.compare(pos, name.size(), name) == 0) {
        best = i;
        best_length = name.size();
      }
    }
    if (best == factors.size()) {
      throw std::invalid_argument("generator '" + generator + "' names unknown factor '" +
                                  word.substr(pos) + "'");
    }
    indices.push_back(best);
    pos += best_length;
  }
  return indices;
}

bool word_less(const SignedWord& a, const SignedWord& b) {
  const int oa = effect_order(a.mask);
  const int ob = effect_order(b.mask);
  return oa != ob ? oa < ob : a.mask < b.mask;
}

std::string roman(int n) {
  static const std::pair<int, const char*> kDigits[] = {
      {10, "X"}, {9, "IX"}, {5, "V"}, {4, "IV"}, {1, "I"}};
  std::string out;
  for (const auto& [value, digits] : kDigits) {
    for (; n >= value; n -= value) out += digits;
  }
  return out;
}

FactorialPlan make_runs(const std::vector<Factor>& factors, const std::vector<EffectMask>& rhs,
                        const std::vector<int>& sign, const std::vector<std::size_t>& base) {
  const Eigen::Index runs = Eigen::Index{1} << base.size();
  const auto k = static_cast<Eigen::Index>(factors.size());
  Eigen::MatrixXi coded(runs, k);
  for (Eigen::Index r = 0; r < runs; ++r) {
    for (std::size_t t = 0; t < base.size(); ++t) {
      coded(r, static_cast<Eigen::Index>(base[t])) = ((r >> t) & 1) ? 1 : -1;
    }
    for (Eigen::Index f = 0; f < k; ++f) {
      const EffectMask word = rhs[static_cast<std::size_t>(f)];
      if (word == 0) continue;
      int product = sign[static_cast<std::size_t>(f)];
      for (Eigen::Index i = 0; i < k; ++i) {
        if ((word >> i) & 1U) product *= coded(r, i);
      }
      coded(r, f) = product;
    }
  }
  Eigen::MatrixXi levels = (coded.array() + 1) / 2;
  return FactorialPlan(factors, std::move(levels));
}

void require_two_level(const std::vector<Factor>& factors) {
  // An empty factor list and repeated names are rejected by FactorialPlan.
  if (factors.size() > kMaxTwoLevelFactors) {
    throw std::invalid_argument("two-level plan has " + std::to_string(factors.size()) +
                                " factors; at most " + std::to_string(kMaxTwoLevelFactors) +
                                " are supported");
  }
  for (const Factor& factor : factors) {
    if (factor.level_count() != 2) {
      throw std::invalid_argument("factor '" + factor.name() + "' has " +
                                  std::to_string(factor.level_count()) +
                                  " levels; a two-level plan needs exactly 2");
    }
  }
}

// The generated factor and the right-hand side text of every generator, in order.
std::vector<std::pair<std::size_t, std::string>> split_generators(const std::vector<Factor>& factors,
                                                                  const std::vector<std::string>& generators) {
  std::vector<std::pair<std::size_t, std::string>> sides;
  for (const std::string& generator : generators) {
    const std::string text = strip_spaces(generator);
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size() ||
        text.find('=', eq + 1) != std::string::npos) {
      throw std::invalid_argument("generator '" + generator +
                                  "' must have the form 'D=ABC' or 'D=-ABC'");
    }
    const std::size_t lhs = find_factor(factors, text.substr(0, eq), generator);
    for (const auto& side : sides) {
      if (side.first == lhs) {
        throw std::invalid_argument("factor '" + factors[lhs].name() +
                                    "' has more than one generator");
      }
    }
    sides.emplace_back(lhs, text.substr(eq + 1));
  }
  return sides;
}

// The right-hand side of `generator` as a signed word of base factors.
SignedWord parse_right_side(std::string word, const std::vector<Factor>& factors, const std::vector<bool>& generated,
                            const std::string& generator) {
  int sign = 1;
  if (word[0] == '-' || word[0] == '+') {
    sign = word[0] == '-' ? -1 : 1;
    word.erase(0, 1);
  }
  if (word.empty()) {
    throw std::invalid_argument("generator '" + generator + "' must have the form 'D=ABC' or 'D=-ABC'");
  }
  EffectMask mask = 0;
  for (const std::size_t i : parse_word(word, factors, generator)) {
    if (generated[i]) {
      throw std::invalid_argument("generator '" + generator + "' uses generated factor '" +
                                  factors[i].name() + "' on its right-hand side");
    }
    if ((mask >> i) & 1U) {
      throw std::invalid_argument("generator '" + generator + "' repeats factor '" + factors[i].name() + "'");
    }
    mask |= EffectMask{1} << i;
  }
  return {mask, sign};
}

// Checks factors and generators, fills the base factors and generator words, and
// returns the runs.
FactorialPlan parse_and_build(std::vector<Factor> factors,
                              const std::vector<std::string>& generators,
                              std::vector<std::size_t>& base,
                              std::vector<SignedWord>& generator_words) {
  require_two_level(factors);
  const std::size_t k = factors.size();
  std::vector<EffectMask> rhs(k, 0);  // per factor: right-hand side of its generator
  std::vector<int> signs(k, 1);       // per factor: sign of its generator
  // First pass finds the generated factors, so that right-hand sides can be checked.
  const auto sides = split_generators(factors, generators);
  std::vector<bool> generated(k, false);
  for (const auto& side : sides) generated[side.first] = true;
  for (std::size_t g = 0; g < sides.size(); ++g) {
    const SignedWord right = parse_right_side(sides[g].second, factors, generated, generators[g]);
    const std::size_t lhs = sides[g].first;
    rhs[lhs] = right.mask;
    signs[lhs] = right.sign;
    generator_words.push_back({right.mask | (EffectMask{1} << lhs), right.sign});
  }
  for (std::size_t i = 0; i < k; ++i) {
    if (!generated[i]) base.push_back(i);
  }
  return make_runs(factors, rhs, signs, base);
}

}  // namespace

FractionalPlan::FractionalPlan(std::vector<Factor> factors,
                               const std::vector<std::string>& generators)
    : plan_(parse_and_build(std::move(factors), generators, base_, generators_)) {
  // Defining relation: all products of generator words.
  const std::size_t p = generators_.size();
  for (std::size_t subset = 1; subset < (std::size_t{1} << p); ++subset) {
    SignedWord word;
    for (std::size_t g = 0; g < p; ++g) {
      if ((subset >> g) & 1U) {
        word.mask ^= generators_[g].mask;
        word.sign *= generators_[g].sign;
      }
    }
    defining_.push_back(word);
  }
  std::sort(defining_.begin(), defining_.end(), word_less);

  // Alias chain of each base column b: the words b * d, d in {I} + defining relation,
  // with column(b * d) = sign(d) * column(b).
  for (std::size_t j = 1; j < (std::size_t{1} << base_.size()); ++j) {
    EffectMask b = 0;
    for (std::size_t t = 0; t < base_.size(); ++t) {
      if ((j >> t) & 1U) b |= EffectMask{1} << base_[t];
    }
    std::vector<SignedWord> words{{b, 1}};
    for (const SignedWord& d : defining_) words.push_back({b ^ d.mask, d.sign});
    std::sort(words.begin(), words.end(), word_less);
    AliasChain chain;
    chain.base_sign = words.front().sign;
    for (SignedWord w : words) {
      w.sign *= chain.base_sign;
      chain.words.push_back(w);
    }
    chains_.push_back(std::move(chain));
  }
}

std::string FractionalPlan::defining_relation_label() const {
  std::string out = "I";
  for (const SignedWord& word : defining_) out += " = " + doe::effect_label(word, factors());
  return out;
}

std::optional<int> FractionalPlan::resolution() const {
  if (defining_.empty()) return std::nullopt;
  return effect_order(defining_.front().mask);  // sorted by order first
}

std::string FractionalPlan::resolution_label() const {
  const std::optional<int> r = resolution();
  return r ? roman(*r) : "full";
}

std::string FractionalPlan::alias_chain_label(const AliasChain& chain) const {
  std::string out;
  for (std::size_t i = 0; i < chain.words.size(); ++i) {
    if (i > 0) out += " = ";
    out += doe::effect_label(chain.words[i], factors());
  }
  return out;
}

std::string FractionalPlan::effect_label(EffectMask mask) const {
  return doe::effect_label(mask, factors());
}

}  // namespace cdpr::doe
