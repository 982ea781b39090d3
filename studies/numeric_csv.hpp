#pragma once
// A CSV file of numbers with a header, read strictly (measurement and pose files): every row
// as many fields as the header, every field a number; the message names the file, the line
// and the column.

#include <string>
#include <vector>

namespace cdpr::studies {

struct NumericTable {
  std::string source;                    ///< the file, for messages
  std::vector<std::string> columns;      ///< the header's names, trimmed
  std::vector<std::vector<double>> rows;
  std::vector<std::size_t> lines;        ///< each row's line in the file (1-based)

  /// The index of `name`, or -1.
  int find(const std::string& name) const;
  /// The index of `name`. @throws std::invalid_argument "SOURCE: no column NAME (columns: ...)".
  std::size_t require(const std::string& name) const;
};

/// A CSV file with a header whose fields are kept as text (labels beside numbers: a plan's run
/// sheet with its responses filled in).
struct TextTable {
  std::string source;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;  ///< every row as many fields as the header
  std::vector<std::size_t> lines;
  int find(const std::string& name) const;
  /// @throws std::invalid_argument "SOURCE: no column NAME (columns: ...)".
  std::size_t require(const std::string& name) const;
  /// The number in row r, column c. @throws std::invalid_argument "SOURCE:LINE: COLUMN: "x" is not a number".
  double number(std::size_t r, std::size_t c) const;
};
/// Reads a CSV file as text. @throws std::invalid_argument when unreadable, without a header or
///         rows, or for a row of another length ("SOURCE:LINE: ...").
TextTable read_text_csv(const std::string& path);

/// Parses CSV text; blank lines and lines starting with '#' are skipped.
/// @throws std::invalid_argument "SOURCE:LINE: ..." for a row of another length or a field
///         that is not a number, and for a file without a header or rows.
NumericTable parse_numeric_csv(const std::string& text, const std::string& source);

/// Reads and parses a file. @throws std::invalid_argument when unreadable or malformed.
NumericTable read_numeric_csv(const std::string& path);

}  // namespace cdpr::studies
