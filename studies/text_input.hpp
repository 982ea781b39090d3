#pragma once
// Numbers typed by a user (a command-line value, a list "x,y,z"), parsed strictly: the whole
// text must be the number(s), and the message names where it came from.

#include <string>
#include <vector>

#include "core/robot/robot.hpp"
#include "core/workspace/workspace.hpp"

namespace cdpr::studies {

/// Parses one number. @throws std::invalid_argument "FLAG "TEXT": "ITEM" is not a number".
double parse_number(const std::string& text, const std::string& flag, const std::string& expected = "a number");

/// Parses exactly `count` comma-separated numbers; `expected` describes them in messages.
/// @throws std::invalid_argument naming the flag.
std::vector<double> parse_numbers(const std::string& text, std::size_t count, const std::string& flag,
                                  const std::string& expected);

/// Parses "x,y,z". @throws std::invalid_argument naming the flag.
core::Vec3 parse_point(const std::string& text, const std::string& flag);

/// "X,Y,Z:X,Y,Z" (m) as a box, for --box. @throws std::invalid_argument naming the text.
core::AxisBox parse_box(const std::string& text);

}  // namespace cdpr::studies
