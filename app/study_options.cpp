#include "app/study_options.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <type_traits>
#include <stdexcept>

#include "studies/text_input.hpp"

namespace cdpr::app {

namespace {

using studies::StudyOption;

// The pointed-to type of a numeric target, or void for a Setter.
template <typename Target>
using Pointee = std::remove_pointer_t<std::conditional_t<std::is_pointer_v<Target>, Target, void*>>;

std::string default_text(const StudyOption::Target& target) {
  return std::visit(
      [](const auto& p) -> std::string {
        using T = Pointee<std::decay_t<decltype(p)>>;
        if constexpr (std::is_same_v<T, std::vector<double>>) {
          std::string text;
          for (double v : *p) text += (text.empty() ? "" : ",") + fmt::format("{:g}", v);
          return text;
        } else if constexpr (std::is_same_v<T, double>) {
          return fmt::format("{:g}", *p);
        } else if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
          return fmt::format("{}", *p);
        } else {
          return "";
        }
      },
      target);
}

bool integral_target(const StudyOption::Target& target) {
  return !std::holds_alternative<double*>(target) && !std::holds_alternative<std::vector<double>*>(target);
}

// " (> 0)", " (>= 8)", " (0 to 4096)": the limits for --help.
std::string limits_text(const StudyOption& option) {
  const bool low = std::isfinite(option.min), high = std::isfinite(option.max);
  if (low && high && option.exclusive_min) return fmt::format(" (> {:g}, <= {:g})", option.min, option.max);
  if (low && high) return fmt::format(" ({:g} to {:g})", option.min, option.max);
  if (low) return fmt::format(" ({} {:g})", option.exclusive_min ? ">" : ">=", option.min);
  if (high) return fmt::format(" (<= {:g})", option.max);
  return "";
}

void check_limits(const StudyOption& option, double value, const std::string& text) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(fmt::format("{} = {} must be a finite number", option.flag, text));
  }
  if (option.exclusive_min && !(value > option.min)) {
    throw std::invalid_argument(fmt::format("{} = {} must be > {:g}", option.flag, text, option.min));
  }
  if (!option.exclusive_min && value < option.min) {
    throw std::invalid_argument(fmt::format("{} = {} must be at least {:g}", option.flag, text, option.min));
  }
  if (value > option.max) {
    throw std::invalid_argument(fmt::format("{} = {} must be at most {:g}", option.flag, text, option.max));
  }
}

// The largest value the target's type holds (a count past it would wrap), and its text.
std::pair<double, std::string> type_max(const StudyOption::Target& target) {
  return std::visit(
      [](const auto& p) -> std::pair<double, std::string> {
        using T = Pointee<std::decay_t<decltype(p)>>;
        // 2^digits - 1 is not a double for 64-bit types: refuse from 2^digits on.
        if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
          return {std::nextafter(std::ldexp(1.0, std::numeric_limits<T>::digits), 0.0),
                  std::to_string(std::numeric_limits<T>::max())};
        }
        return {std::numeric_limits<double>::infinity(), "inf"};
      },
      target);
}

double parse_checked(const StudyOption& option, const std::string& text) {
  const double value = studies::parse_number(text, option.flag);
  if (integral_target(option.target) && value != std::floor(value)) {
    throw std::invalid_argument(fmt::format("{} = {} must be a whole number", option.flag, text));
  }
  check_limits(option, value, text);
  const auto [largest, largest_text] = type_max(option.target);
  if (value > largest) {
    throw std::invalid_argument(fmt::format("{} = {} must be at most {}", option.flag, text, largest_text));
  }
  return value;
}

void store(const StudyOption::Target& target, double value) {
  std::visit(
      [value](const auto& p) {
        using T = Pointee<std::decay_t<decltype(p)>>;
        if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) *p = static_cast<T>(value);
      },
      target);
}

}  // namespace


void StudyOptions::add(CLI::App& command, const std::vector<StudyOption>& options) {
  for (const StudyOption& option : options) {
    if (auto* flag = std::get_if<bool*>(&option.target)) {
      command.add_flag(option.flag, **flag, option.help);
    } else if (auto* text = std::get_if<std::string*>(&option.target)) {
      command.add_option(option.flag, **text, option.help);
    } else if (std::holds_alternative<StudyOption::Setter>(option.target)) {
      texts_.emplace_back();
      command.add_option(option.flag, texts_.back(), option.help)->default_str(option.default_text)->type_name("TEXT");
      pending_.push_back({option, &texts_.back(), nullptr});
    } else if (std::holds_alternative<std::vector<double>*>(option.target)) {
      lists_.emplace_back();
      command.add_option(option.flag, lists_.back(), option.help + limits_text(option) + " (default " +
                                                        default_text(option.target) + ")")
          ->delimiter(',')
          ->type_name("FLOAT,...");
      pending_.push_back({option, nullptr, &lists_.back()});
    } else {
      texts_.emplace_back();
      command.add_option(option.flag, texts_.back(), option.help + limits_text(option))
          ->default_str(default_text(option.target))
          ->type_name(integral_target(option.target) ? "INT" : "FLOAT");
      pending_.push_back({option, &texts_.back(), nullptr});
    }
  }
}

void StudyOptions::apply(const CLI::App& command) const {
  for (const Pending& p : pending_) {
    if (command.count(p.option.flag) == 0) continue;
    if (const auto* set = std::get_if<StudyOption::Setter>(&p.option.target)) {
      (*set)(*p.text);
    } else if (p.text) {
      store(p.option.target, parse_checked(p.option, *p.text));
    } else {
      std::vector<double>& values = *std::get<std::vector<double>*>(p.option.target);
      values.clear();
      for (const std::string& item : *p.list) values.push_back(parse_checked(p.option, item));
    }
  }
}

}  // namespace cdpr::app
