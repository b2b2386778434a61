#pragma once
/// A small reader for numeric CSV tables (data sets such as data/friction-test-i-synthetic.csv).
///
/// Format: one header row of column names, then rows of numbers separated by commas.
/// A '#' starts a comment that runs to the end of the line (whole-line comments are kept in
/// CsvTable::comments); blank lines are skipped; spaces around cells and names are ignored;
/// a name may be wrapped in double quotes. Units belong in the column names (`weight_kg`).
/// Every cell must be a finite number. Errors are ParseError(file, line, column name, what).
#include <optional>
#include <string>
#include <vector>

namespace slender::io {

struct CsvRow {
  int line = 0;                ///< 1-based line in the file
  std::vector<double> values;  ///< one per column
};

struct CsvTable {
  std::string file;                  ///< name used in messages
  int header_line = 0;               ///< 1-based line of the header
  std::vector<std::string> columns;  ///< names, in file order
  std::vector<CsvRow> rows;
  std::vector<std::string> comments;  ///< whole-line comments, without the '#' and leading space

  /// Index of a column, if the header has it.
  std::optional<size_t> find_column(const std::string& name) const;
  /// Index of a column. @throws ParseError(file, header_line, name, "missing column ...").
  size_t column(const std::string& name) const;
};

/// Parses CSV text. @throws ParseError for no header, an empty or duplicate column name,
///   a row with too few or too many cells (key: the first missing or extra column), or a cell
///   that is not a finite number (key: its column).
CsvTable parse_csv(const std::string& text, const std::string& file_name);

/// Reads and parses a file; its comments are those of its sidecar FILE-metadata.json when the file
/// has no '#' lines (csv_metadata.hpp). @throws ParseError (also when it cannot be read, or its
/// sidecar is malformed).
CsvTable read_csv(const std::string& path);

}  // namespace slender::io
