#include "slender/io/csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/io/csv_metadata.hpp"

namespace slender::io {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::string unquote(const std::string& name) {
  if (name.size() >= 2 && name.front() == '"' && name.back() == '"') return trim(name.substr(1, name.size() - 2));
  return name;
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

std::optional<size_t> CsvTable::find_column(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  return std::nullopt;
}

size_t CsvTable::column(const std::string& name) const {
  if (const auto i = find_column(name)) return *i;
  throw ParseError(file, header_line, name, fmt::format("missing column; the header has: {}", join(columns)));
}

CsvTable parse_csv(const std::string& text, const std::string& file_name) {
  CsvTable table;
  table.file = file_name;
  std::istringstream in(text);
  std::string raw;
  int line_number = 0;
  while (std::getline(in, raw)) {
    ++line_number;
    const auto hash = raw.find('#');
    const std::string body = trim(raw.substr(0, hash));
    if (body.empty()) {
      if (hash != std::string::npos) table.comments.push_back(trim(raw.substr(hash + 1)));
      continue;
    }
    const auto cells = split_cells(body);
    if (table.columns.empty()) {
      table.header_line = line_number;
      for (size_t i = 0; i < cells.size(); ++i) {
        const std::string name = unquote(cells[i]);
        if (name.empty())
          throw ParseError(file_name, line_number, "", fmt::format("header: column {} has no name", i + 1));
        if (table.find_column(name))
          throw ParseError(file_name, line_number, name, "header: duplicate column name");
        table.columns.push_back(name);
      }
      continue;
    }
    if (cells.size() < table.columns.size())
      throw ParseError(file_name, line_number, table.columns[cells.size()],
                       fmt::format("ragged row: {} cells, the header has {} columns", cells.size(),
                                   table.columns.size()));
    if (cells.size() > table.columns.size())
      throw ParseError(file_name, line_number, fmt::format("column {}", table.columns.size() + 1),
                       fmt::format("ragged row: {} cells, the header has {} columns", cells.size(),
                                   table.columns.size()));
    CsvRow row;
    row.line = line_number;
    for (size_t i = 0; i < cells.size(); ++i) {
      const std::string& cell = cells[i];
      double v = 0.0;
      const char* begin = cell.data();
      const char* end = begin + cell.size();
      if (!cell.empty() && *begin == '+') ++begin;  // from_chars takes no leading '+'
      const auto [ptr, ec] = std::from_chars(begin, end, v);
      if (cell.empty())
        throw ParseError(file_name, line_number, table.columns[i], "empty cell; expected a number");
      if (ec != std::errc() || ptr != end || !std::isfinite(v))
        throw ParseError(file_name, line_number, table.columns[i],
                         fmt::format("'{}' is not a finite number", cell));
      row.values.push_back(v);
    }
    table.rows.push_back(std::move(row));
  }
  if (table.columns.empty()) throw ParseError(file_name, line_number, "", "no header row of column names");
  return table;
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, 0, "", "cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  CsvTable table = parse_csv(text.str(), path);
  // A file without '#' lines carries its comments in its sidecar (csv_metadata.hpp); one written
  // with --csv-comments has the same text in both, so the file's own lines win.
  if (table.comments.empty())
    if (const auto metadata = read_csv_metadata(path)) table.comments = metadata->comments;
  return table;
}

}  // namespace slender::io
