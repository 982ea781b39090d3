#pragma once
// The number of fields of an aggregate, at compile time. A serialiser that must write every
// field of a struct checks `static_assert(field_count<T>() == N)` beside its list: a field
// added to the struct and forgotten in the list fails the build instead of silently leaving
// the field out of a file or a cache key.

#include <cstddef>
#include <type_traits>
#include <utility>

namespace cdpr::core {

namespace detail {

// Converts to any field type; only ever used unevaluated.
struct AnyField {
  template <typename T, typename = std::enable_if_t<!std::is_lvalue_reference_v<T>>>
  operator T() const;
};

template <typename T, typename Indices, typename = void>
struct BraceConstructible : std::false_type {};

template <typename T, std::size_t... I>
struct BraceConstructible<T, std::index_sequence<I...>, std::void_t<decltype(T{(void(I), AnyField{})...})>>
    : std::true_type {};

}  // namespace detail

/// The number of fields of the aggregate T (brace-initialisable from that many values, not one more).
template <typename T, std::size_t N = 0>
constexpr std::size_t field_count() {
  static_assert(std::is_aggregate_v<T>, "field_count: T must be an aggregate");
  if constexpr (detail::BraceConstructible<T, std::make_index_sequence<N + 1>>::value) {
    return field_count<T, N + 1>();
  } else {
    return N;
  }
}

}  // namespace cdpr::core
