#pragma once
// One table per enum: every enumerator with its name, written once. to_string, parsing and
// the list of choices in messages all read it, and a static_assert beside each table checks
// that it names every enumerator, in order (enum_count below counts them).

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace cdpr::core {

namespace detail {

// True when V is a named enumerator. GCC and clang spell a template argument that names no
// enumerator as a cast of a number, "(cdpr::core::Joint)3", and a named one by its name,
// "cdpr::core::Joint::kDR" (or "(anonymous namespace)::Kind::kA"): the value text ends in
// digits right after a ')' only when it is no enumerator.
template <auto V>
constexpr bool is_named_enumerator() {
  constexpr std::string_view signature = __PRETTY_FUNCTION__;
  constexpr std::size_t at = signature.find("V = ");
  static_assert(at != std::string_view::npos, "enum_count: unknown compiler signature format");
  constexpr std::string_view value = signature.substr(at + 4, signature.rfind(']') - at - 4);
  std::size_t digits = value.size();
  while (digits > 0 && value[digits - 1] >= '0' && value[digits - 1] <= '9') --digits;
  const bool cast_of_number = digits < value.size() && digits > 0 && value[digits - 1] == ')';
  return !cast_of_number;
}

}  // namespace detail

/// The number of enumerators of E, whose values run 0, 1, 2, ... without gaps.
template <typename E, int N = 0>
constexpr std::size_t enum_count() {
  if constexpr (detail::is_named_enumerator<static_cast<E>(N)>()) {
    return enum_count<E, N + 1>();
  } else {
    return static_cast<std::size_t>(N);
  }
}

/// Every enumerator of E with its name, in enumerator order.
template <typename E, std::size_t N>
struct EnumNames {
  std::array<std::pair<E, const char*>, N> entries;

  /// True when entry i holds enumerator i and every enumerator has an entry.
  constexpr bool complete() const {
    if (N != enum_count<E>()) return false;
    for (std::size_t i = 0; i < N; ++i) {
      if (static_cast<std::size_t>(entries[i].first) != i) return false;
    }
    return true;
  }
  constexpr const char* name(E value) const { return entries[static_cast<std::size_t>(value)].second; }
  /// The enumerator named `text`, if any (exact match).
  constexpr std::optional<E> find(std::string_view text) const {
    for (const auto& [value, name] : entries) {
      if (text == name) return value;
    }
    return std::nullopt;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& entry : entries) out.emplace_back(entry.second);
    return out;
  }
  constexpr std::array<E, N> values() const {
    std::array<E, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = entries[i].first;
    return out;
  }
};

template <typename E, typename... Names>
constexpr EnumNames<E, sizeof...(Names)> enum_names(std::pair<E, Names>... entries) {
  return {{{std::pair<E, const char*>(entries.first, entries.second)...}}};
}

/// Parses `text` with the table.
/// @throws std::invalid_argument: `WHAT "text" is not one of a, b, c`.
template <typename E, std::size_t N>
E parse_enum(const EnumNames<E, N>& table, const std::string& text, const std::string& what) {
  if (const std::optional<E> value = table.find(text)) return *value;
  std::string choices;
  for (const auto& entry : table.entries) choices += (choices.empty() ? "" : ", ") + std::string(entry.second);
  throw std::invalid_argument(what + " \"" + text + "\" is not one of " + choices);
}

}  // namespace cdpr::core
