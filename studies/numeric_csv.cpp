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

// The CSV text's header and rows, in order: blank lines and '#' lines skipped, every row as
// many fields as the header. on_header(columns, line) and on_row(fields, line) see each.
template <typename OnHeader, typename OnRow>
void for_each_row(const std::string& text, const std::string& source, OnHeader on_header, OnRow on_row) {
  std::stringstream in(text);
  std::string line;
  std::size_t columns = 0;
  bool rows = false;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const std::string content = trimmed(line);
    if (content.empty() || content.front() == '#') continue;
    std::vector<std::string> items = fields(content);
    if (columns == 0) {
      columns = items.size();
      on_header(std::move(items), number);
      continue;
    }
    if (items.size() != columns) {
      throw std::invalid_argument(fmt::format("{}:{}: {} fields for the header's {} columns", source, number, items.size(),
                                              columns));
    }
    on_row(std::move(items), number);
    rows = true;
  }
  if (columns == 0) throw std::invalid_argument(source + ": no header (a first line naming the columns)");
  if (!rows) throw std::invalid_argument(source + ": no rows after the header");
}

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read " + path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

int NumericTable::find(const std::string& name) const { return column_index(columns, name); }

std::size_t NumericTable::require(const std::string& name) const { return required_column(source, columns, name); }

NumericTable parse_numeric_csv(const std::string& text, const std::string& source) {
  NumericTable t;
  t.source = source;
  const auto header = [&](std::vector<std::string> columns, std::size_t) { t.columns = std::move(columns); };
  const auto row = [&](std::vector<std::string> items, std::size_t number) {
    std::vector<double> values;
    for (std::size_t c = 0; c < items.size(); ++c) {
      const std::string where = fmt::format("{}:{}: column {}", source, number, t.columns[c]);
      const double v = parse_number(items[c], where);
      if (!std::isfinite(v)) throw std::invalid_argument(fmt::format("{}: \"{}\" is not a finite number", where, items[c]));
      values.push_back(v);
    }
    t.rows.push_back(std::move(values));
    t.lines.push_back(number);
  };
  for_each_row(text, source, header, row);
  return t;
}

NumericTable read_numeric_csv(const std::string& path) { return parse_numeric_csv(file_text(path), path); }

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
  TextTable t;
  t.source = path;
  const auto header = [&](std::vector<std::string> columns, std::size_t number) {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (column_index(columns, columns[i]) != static_cast<int>(i)) {
        throw std::invalid_argument(fmt::format("{}:{}: the header names column {} twice", path, number, columns[i]));
      }
    }
    t.columns = std::move(columns);
  };
  const auto row = [&](std::vector<std::string> items, std::size_t number) {
    t.rows.push_back(std::move(items));
    t.lines.push_back(number);
  };
  for_each_row(file_text(path), path, header, row);
  return t;
}

}  // namespace cdpr::studies
