#include "studies/text_input.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace cdpr::studies {

namespace {

// The number `item` (a part of `text`), or a message naming both.
double parse_item(const std::string& item, const std::string& text, const std::string& flag,
                  const std::string& expected) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(item, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != item.size()) {
    throw std::invalid_argument(
        fmt::format("{} \"{}\": \"{}\" is not a number (expected {})", flag, text, item, expected));
  }
  return value;
}

}  // namespace

double parse_number(const std::string& text, const std::string& flag, const std::string& expected) {
  return parse_item(text, text, flag, expected);
}

std::vector<double> parse_numbers(const std::string& text, std::size_t count, const std::string& flag,
                                  const std::string& expected) {
  std::vector<double> values;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t comma = text.find(',', begin);
    const std::string item = text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    values.push_back(parse_item(item, text, flag, expected));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  if (values.size() != count) {
    throw std::invalid_argument(fmt::format("{} \"{}\" must be {} comma-separated numbers {}", flag, text,
                                            count, expected));
  }
  return values;
}

core::Vec3 parse_point(const std::string& text, const std::string& flag) {
  const std::vector<double> v = parse_numbers(text, 3, flag, "X,Y,Z (m)");
  return core::Vec3(v[0], v[1], v[2]);
}

core::AxisBox parse_box(const std::string& text) {
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos) {
    throw std::invalid_argument(fmt::format("--box \"{}\": expected MIN:MAX, e.g. -1,-1,0.5:1,1,2.5", text));
  }
  return {parse_point(text.substr(0, colon), "--box MIN"), parse_point(text.substr(colon + 1), "--box MAX")};
}

}  // namespace cdpr::studies
