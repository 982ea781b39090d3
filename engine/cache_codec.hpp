#pragma once
// The stage cache's codec (engine/stage_cache.hpp): a result is written as its fields in the
// order its CacheFields list gives them, with no key names, under its type's name and format
// version. It is separate from every public file: renaming a summary.json key changes no
// cache. A cached result of another name, version or layout (a field added, removed or of
// another type) reads as stale and is recomputed, never misread.
//
// A type joins by specialising CacheFields with its field list, written once for both
// directions (S is the type, const when writing):
//   template <> struct CacheFields<Box> {
//     static constexpr const char* kName = "box";  // top-level results only: name, version
//     static constexpr int kVersion = 1;
//     template <typename Archive, typename S> static void visit(Archive& a, S& s) { a(s.min, s.max); }
//   };
// Doubles keep their bits (17 significant digits; NaN and infinities as text).

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace cdpr::engine {

/// The field list of T (specialised beside T's codec).
template <typename T>
struct CacheFields;

/// A cached text that is not of the reader's layout: another name, version or field list.
struct StaleCache : std::runtime_error {
  using std::runtime_error::runtime_error;
};

namespace detail {

template <typename T>
struct is_std_vector : std::false_type {};
template <typename T, typename A>
struct is_std_vector<std::vector<T, A>> : std::true_type {};
template <typename T>
struct is_std_array : std::false_type {};
template <typename T, std::size_t N>
struct is_std_array<std::array<T, N>> : std::true_type {};
template <typename T>
struct is_optional : std::false_type {};
template <typename T>
struct is_optional<std::optional<T>> : std::true_type {};
template <typename T>
struct is_pair : std::false_type {};
template <typename A, typename B>
struct is_pair<std::pair<A, B>> : std::true_type {};
template <typename T>
struct is_map : std::false_type {};
template <typename K, typename V, typename C, typename A>
struct is_map<std::map<K, V, C, A>> : std::true_type {};
template <typename T>
struct is_eigen_fixed : std::false_type {};
template <typename S, int R, int C, int O, int MR, int MC>
struct is_eigen_fixed<Eigen::Matrix<S, R, C, O, MR, MC>> : std::bool_constant<(R > 0 && C > 0)> {};

inline nlohmann::json double_json(double x) {
  if (std::isfinite(x)) return x;
  return std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf");
}

}  // namespace detail

/// Writes fields in order into a JSON array.
class CacheWriter {
 public:
  template <typename... T>
  void operator()(const T&... values) {
    (write(values), ...);
  }
  nlohmann::json take() { return std::move(fields_); }

 private:
  template <typename T>
  void write(const T& value) {
    fields_.push_back(encode(value));
  }
  template <typename T>
  static nlohmann::json encode(const T& value) {
    if constexpr (std::is_same_v<T, bool> || std::is_integral_v<T> || std::is_same_v<T, std::string>) {
      return value;
    } else if constexpr (std::is_floating_point_v<T>) {
      return detail::double_json(static_cast<double>(value));
    } else if constexpr (std::is_enum_v<T>) {
      return static_cast<std::int64_t>(value);
    } else if constexpr (detail::is_optional<T>::value) {
      return value ? nlohmann::json::array({encode(*value)}) : nlohmann::json(nullptr);
    } else if constexpr (detail::is_pair<T>::value) {
      return nlohmann::json::array({encode(value.first), encode(value.second)});
    } else if constexpr (detail::is_std_vector<T>::value || detail::is_std_array<T>::value || detail::is_map<T>::value) {
      nlohmann::json out = nlohmann::json::array();
      for (const auto& element : value) out.push_back(encode(element));
      return out;
    } else if constexpr (detail::is_eigen_fixed<T>::value) {
      nlohmann::json out = nlohmann::json::array();
      for (Eigen::Index i = 0; i < value.size(); ++i) out.push_back(detail::double_json(value.data()[i]));
      return out;
    } else {
      CacheWriter inner;
      CacheFields<T>::visit(inner, value);
      return inner.take();
    }
  }

  nlohmann::json fields_ = nlohmann::json::array();
};

/// Reads fields in the order they were written; any difference of layout throws StaleCache.
class CacheReader {
 public:
  explicit CacheReader(const nlohmann::json& fields) : fields_(fields) {
    if (!fields_.is_array()) throw StaleCache("not a field list");
  }
  template <typename... T>
  void operator()(T&... values) {
    (read(values), ...);
  }
  /// Every field read: none left over.
  void finish() const {
    if (next_ != fields_.size()) throw StaleCache("more fields than the reader's list");
  }

 private:
  template <typename T>
  void read(T& value) {
    if (next_ >= fields_.size()) throw StaleCache("fewer fields than the reader's list");
    decode(fields_[next_++], &value);
  }
  static double decode_double(const nlohmann::json& j) {
    if (j.is_number_float()) return j.get<double>();  // the writer's doubles are floats: an integer is another field
    if (j == "nan") return std::numeric_limits<double>::quiet_NaN();
    if (j == "inf") return std::numeric_limits<double>::infinity();
    if (j == "-inf") return -std::numeric_limits<double>::infinity();
    throw StaleCache("a number expected");
  }
  // An integer of T's range (a field retyped, or its sign changed, reads as stale).
  template <typename T>
  static T decode_integer(const nlohmann::json& j) {
    if (j.is_number_unsigned()) {
      const auto v = j.get<std::uint64_t>();
      if (v <= static_cast<std::uint64_t>(std::numeric_limits<T>::max())) return static_cast<T>(v);
    } else if (j.is_number_integer()) {
      const auto v = j.get<std::int64_t>();
      const bool fits = std::is_signed_v<T> ? v >= static_cast<std::int64_t>(std::numeric_limits<T>::min()) &&
                                                  v <= static_cast<std::int64_t>(std::numeric_limits<T>::max())
                                            : v >= 0 && static_cast<std::uint64_t>(v) <= std::numeric_limits<T>::max();
      if (fits) return static_cast<T>(v);
    }
    throw StaleCache("an integer of the field's range expected");
  }
  template <typename T>
  static void decode(const nlohmann::json& j, T* value) {
    if constexpr (std::is_same_v<T, bool>) {
      if (!j.is_boolean()) throw StaleCache("a boolean expected");
      *value = j.get<bool>();
    } else if constexpr (std::is_integral_v<T>) {
      *value = decode_integer<T>(j);
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (!j.is_string()) throw StaleCache("a text expected");
      *value = j.get<std::string>();
    } else if constexpr (std::is_floating_point_v<T>) {
      *value = static_cast<T>(decode_double(j));
    } else if constexpr (std::is_enum_v<T>) {
      if (!j.is_number_integer()) throw StaleCache("an enumerator expected");
      *value = static_cast<T>(j.get<std::int64_t>());
    } else {
      decode_composite(j, value);
    }
  }
  template <typename T>
  static void decode_composite(const nlohmann::json& j, T* value) {
    if constexpr (detail::is_optional<T>::value) {
      if (j.is_null()) {
        value->reset();
        return;
      }
      typename T::value_type inner{};
      decode(element(j, 0, 1), &inner);
      *value = std::move(inner);
    } else if constexpr (detail::is_pair<T>::value) {
      decode(element(j, 0, 2), &value->first);
      decode(element(j, 1, 2), &value->second);
    } else if constexpr (detail::is_std_vector<T>::value) {
      if (!j.is_array()) throw StaleCache("a list expected");
      value->assign(j.size(), typename T::value_type{});
      for (std::size_t i = 0; i < j.size(); ++i) decode(j[i], &(*value)[i]);
    } else if constexpr (detail::is_std_array<T>::value) {
      for (std::size_t i = 0; i < value->size(); ++i) decode(element(j, i, value->size()), &(*value)[i]);
    } else if constexpr (detail::is_map<T>::value) {
      if (!j.is_array()) throw StaleCache("a map expected");
      value->clear();
      for (const nlohmann::json& entry : j) {
        std::pair<typename T::key_type, typename T::mapped_type> kv;
        decode(entry, &kv);
        value->insert(std::move(kv));
      }
    } else if constexpr (detail::is_eigen_fixed<T>::value) {
      const auto n = static_cast<std::size_t>(value->size());
      for (std::size_t i = 0; i < n; ++i) value->data()[i] = decode_double(element(j, i, n));
    } else {
      CacheReader inner(j);
      CacheFields<T>::visit(inner, *value);
      inner.finish();
    }
  }
  // Element i of an array that must hold exactly n.
  static const nlohmann::json& element(const nlohmann::json& j, std::size_t i, std::size_t n) {
    if (!j.is_array() || j.size() != n) throw StaleCache("a list of another length");
    return j[i];
  }

  const nlohmann::json& fields_;
  std::size_t next_ = 0;
};

/// "name/v<version>": the format a cached result of T is written in.
template <typename T>
std::string cache_format() {
  return std::string(CacheFields<T>::kName) + "/v" + std::to_string(CacheFields<T>::kVersion);
}

/// The cache text of `value`: {"format": ..., "fields": [...]}.
template <typename T>
std::string cache_encode(const T& value) {
  CacheWriter writer;
  CacheFields<T>::visit(writer, value);
  return nlohmann::json{{"format", cache_format<T>()}, {"fields", writer.take()}}.dump();
}

/// Reads a cache text into `value`. @throws StaleCache when it is of another format or
/// layout; nlohmann::json::exception when it is not JSON.
template <typename T>
void cache_decode(const std::string& text, T* value) {
  const nlohmann::json j = nlohmann::json::parse(text);
  if (!j.is_object() || !j.contains("format") || j["format"] != cache_format<T>() || !j.contains("fields")) {
    throw StaleCache("written in another format than " + cache_format<T>());
  }
  *value = T{};
  CacheReader reader(j["fields"]);
  CacheFields<T>::visit(reader, *value);
  reader.finish();
}

}  // namespace cdpr::engine
