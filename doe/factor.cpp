#include "doe/factor.hpp"

#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace cdpr::doe {
namespace {

void check_name(const std::string& name) {
  bool ok = !name.empty();
  for (const char c : name) {
    if (std::isspace(static_cast<unsigned char>(c)) || c == ':' || c == '=' || c == '+' ||
        c == '-') {
      ok = false;
    }
  }
  if (!ok) {
    throw std::invalid_argument("factor name '" + name +
                                "' must be non-empty and contain no whitespace or any of ':=+-'");
  }
}

void check_level_count(const std::string& name, std::size_t count) {
  if (count < 2) {
    throw std::invalid_argument("factor '" + name + "' has " + std::to_string(count) +
                                " level(s); at least 2 are required");
  }
}

std::string format_value(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

}  // namespace

Factor::Factor(std::string name, std::vector<double> values, std::vector<std::string> labels)
    : name_(std::move(name)), values_(std::move(values)), labels_(std::move(labels)) {}

Factor Factor::numeric(std::string name, std::vector<double> levels) {
  check_name(name);
  check_level_count(name, levels.size());
  std::vector<std::string> labels;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    if (!std::isfinite(levels[i])) {
      throw std::invalid_argument("factor '" + name + "' level " + std::to_string(i) +
                                  " = " + format_value(levels[i]) + " must be finite");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (levels[j] == levels[i]) {
        throw std::invalid_argument("factor '" + name + "' repeats level " +
                                    format_value(levels[i]) + "; levels must be distinct");
      }
    }
    labels.push_back(format_value(levels[i]));
  }
  return Factor(std::move(name), std::move(levels), std::move(labels));
}

Factor Factor::categorical(std::string name, std::vector<std::string> labels) {
  check_name(name);
  check_level_count(name, labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i].empty()) {
      throw std::invalid_argument("factor '" + name + "' level " + std::to_string(i) +
                                  " has an empty label");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (labels[j] == labels[i]) {
        throw std::invalid_argument("factor '" + name + "' repeats level '" + labels[i] +
                                    "'; levels must be distinct");
      }
    }
  }
  return Factor(std::move(name), {}, std::move(labels));
}

void Factor::check_index(std::size_t index) const {
  if (index >= labels_.size()) {
    throw std::invalid_argument("factor '" + name_ + "' level index " + std::to_string(index) +
                                " must be below the level count " +
                                std::to_string(labels_.size()));
  }
}

double Factor::value(std::size_t index) const {
  if (!is_numeric()) {
    throw std::invalid_argument("factor '" + name_ + "' is categorical and has no numeric value");
  }
  check_index(index);
  return values_[index];
}

const std::string& Factor::label(std::size_t index) const {
  check_index(index);
  return labels_[index];
}

double Factor::coded(std::size_t index) const {
  check_index(index);
  return -1.0 + 2.0 * static_cast<double>(index) / static_cast<double>(labels_.size() - 1);
}

std::vector<Factor> two_level_factors(const std::vector<std::string>& names) {
  std::vector<Factor> factors;
  factors.reserve(names.size());
  for (const std::string& name : names) factors.push_back(Factor::numeric(name, {-1.0, 1.0}));
  return factors;
}

}  // namespace cdpr::doe
