#pragma once
// Reading one table of a plan file (TOML): typed values with the file, line and column of
// every mistake. The plan file's reader (plan_file.cpp) and each response kind's parser
// (responses/) share it.

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "core/robot/robot.hpp"

namespace cdpr::studies {

/// Where a node is, for messages: "plan.toml:12:3".
std::string where(const std::string& source, const toml::source_region& region);
std::string where(const std::string& source, const toml::node& node);

/// @throws std::invalid_argument "SOURCE:LINE:COLUMN: KEY: MESSAGE" at `node`.
[[noreturn]] void fail(const std::string& source, const toml::node& node, const std::string& key,
                       const std::string& message);

/// @throws std::invalid_argument for the first key of `table` not in `allowed`, naming the
///         nearest allowed key and every allowed one.
void reject_unknown(const std::string& source, const toml::table& table, const std::string& section,
                    const std::vector<std::string>& allowed);

/// A reader of one table, naming its keys in messages ("response[2].points").
class Section {
 public:
  Section(const std::string& source, const toml::table& table, std::string name)
      : source_(source), table_(table), name_(std::move(name)) {}

  const toml::node* find(const std::string& key) const { return table_.get(key); }
  std::string key(const std::string& k) const { return name_.empty() ? k : name_ + "." + k; }

  std::string text(const std::string& k) const {
    const toml::node& n = require(k);
    if (!n.is_string()) fail(source_, n, key(k), "must be a string");
    return std::string(*n.value<std::string>());
  }
  std::optional<std::string> optional_text(const std::string& k) const {
    return find(k) ? std::optional<std::string>(text(k)) : std::nullopt;
  }
  double number(const std::string& k) const { return as_number(require(k), key(k)); }
  double number_or(const std::string& k, double fallback) const { return find(k) ? number(k) : fallback; }
  std::int64_t integer_or(const std::string& k, std::int64_t fallback, std::int64_t low) const {
    const toml::node* n = find(k);
    if (!n) return fallback;
    if (!n->is_integer()) fail(source_, *n, key(k), "must be an integer");
    const std::int64_t v = *n->value<std::int64_t>();
    if (v < low) fail(source_, *n, key(k), fmt::format("{} must be at least {}", v, low));
    return v;
  }
  bool flag_or(const std::string& k, bool fallback) const {
    const toml::node* n = find(k);
    if (!n) return fallback;
    if (!n->is_boolean()) fail(source_, *n, key(k), "must be true or false");
    return *n->value<bool>();
  }
  core::Vec3 point(const std::string& k) const { return as_point(require(k), key(k)); }
  const toml::node& require(const std::string& k) const {
    const toml::node* n = find(k);
    if (!n) fail(source_, table_, key(k), "missing (required)");
    return *n;
  }
  double as_number(const toml::node& n, const std::string& k) const {
    if (!n.is_number()) fail(source_, n, k, "must be a number");
    const double v = *n.value<double>();
    if (!std::isfinite(v)) fail(source_, n, k, "must be finite");
    return v;
  }
  core::Vec3 as_point(const toml::node& n, const std::string& k) const {
    const toml::array* a = n.as_array();
    if (!a || a->size() != 3) fail(source_, n, k, "must be a point [x, y, z] (m)");
    return core::Vec3(as_number(*a->get(0), k), as_number(*a->get(1), k), as_number(*a->get(2), k));
  }
  const std::string& source() const { return source_; }
  const toml::table& table() const { return table_; }
  const std::string& name() const { return name_; }

 private:
  const std::string& source_;
  const toml::table& table_;
  std::string name_;
};

}  // namespace cdpr::studies
