#include "studies/numeric_csv.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "studies/text_input.hpp"

namespace cdpr::studies {

namespace {

std::string trimmed(const std::string& s) {
  const std::size_t begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  return s.substr(begin, s.find_last_not_of(" \t\r") - begin + 1);
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) out.push_back(trimmed(field));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

int column_index(const std::vector<std::string>& columns, const std::string& name) {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

std::size_t required_column(const std::string& source, const std::vector<std::string>& columns, const std::string& name) {
  const int i = column_index(columns, name);
  if (i < 0) throw std::invalid_argument(fmt::format("{}: no column {} (columns: {})", source, name, fmt::join(columns, ", ")));
  return static_cast<std::size_t>(i);
}

}  // namespace

int NumericTable::find(const std::string& name) const { return column_index(columns, name); }

std::size_t NumericTable::require(const std::string& name) const { return required_column(source, columns, name); }

NumericTable parse_numeric_csv(const std::string& text, const std::string& source) {
  NumericTable t;
  t.source = source;
  std::stringstream in(text);
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const std::string content = trimmed(line);
    if (content.empty() || content.front() == '#') continue;
    if (t.columns.empty()) {
      t.columns = fields(content);
      continue;
    }
    const std::vector<std::string> items = fields(content);
    if (items.size() != t.columns.size()) {
      throw std::invalid_argument(fmt::format("{}:{}: {} fields for the header's {} columns", source, number, items.size(),
                                              t.columns.size()));
    }
    std::vector<double> row;
    for (std::size_t c = 0; c < items.size(); ++c) {
      const std::string where = fmt::format("{}:{}: column {}", source, number, t.columns[c]);
      const double v = parse_number(items[c], where);
      if (!std::isfinite(v)) throw std::invalid_argument(fmt::format("{}: \"{}\" is not a finite number", where, items[c]));
      row.push_back(v);
    }
    t.rows.push_back(std::move(row));
    t.lines.push_back(number);
  }
  if (t.columns.empty()) throw std::invalid_argument(source + ": no header (a first line naming the columns)");
  if (t.rows.empty()) throw std::invalid_argument(source + ": no rows after the header");
  return t;
}

NumericTable read_numeric_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read " + path);
  std::stringstream text;
  text << in.rdbuf();
  return parse_numeric_csv(text.str(), path);
}

int TextTable::find(const std::string& name) const { return column_index(columns, name); }

std::size_t TextTable::require(const std::string& name) const { return required_column(source, columns, name); }

double TextTable::number(std::size_t r, std::size_t c) const {
  const std::string& field = rows[r][c];
  char* end = nullptr;
  const double v = std::strtod(field.c_str(), &end);
  if (field.empty() || *end != '\0' || !std::isfinite(v)) {
    throw std::invalid_argument(fmt::format("{}:{}: {}: \"{}\" is not a finite number", source, lines[r], columns[c], field));
  }
  return v;
}

TextTable read_text_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(fmt::format("cannot read \"{}\"", path));
  TextTable t;
  t.source = path;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (trimmed(line).empty() || trimmed(line)[0] == '#') continue;
    if (t.columns.empty()) {
      t.columns = fields(trimmed(line));
      for (std::size_t i = 0; i < t.columns.size(); ++i) {
        if (column_index(t.columns, t.columns[i]) != static_cast<int>(i)) {
          throw std::invalid_argument(fmt::format("{}:{}: the header names column {} twice", path, number, t.columns[i]));
        }
      }
      continue;
    }
    std::vector<std::string> row = fields(trimmed(line));
    if (row.size() != t.columns.size()) {
      throw std::invalid_argument(fmt::format("{}:{}: {} fields where the header has {}", path, number, row.size(), t.columns.size()));
    }
    t.rows.push_back(std::move(row));
    t.lines.push_back(number);
  }
  if (t.columns.empty() || t.rows.empty()) throw std::invalid_argument(fmt::format("{}: no header or no rows", path));
  return t;
}

}  // namespace cdpr::studies
