#include "slender/io/text_table.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "io/detail/unit_text.hpp"

namespace slender::io {

namespace {
// Display width of a UTF-8 string: counts code points, not bytes.
size_t display_width(const std::string& s) {
  size_t n = 0;
  for (unsigned char c : s)
    if ((c & 0xC0) != 0x80) ++n;
  return n;
}
bool looks_numeric(const std::string& s) {
  return !s.empty() && (std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '-' || s[0] == '+');
}
}  // namespace

TextTable::TextTable(std::vector<std::string> headers) : headers_(std::move(headers)) {}

void TextTable::add_row(std::vector<std::string> cells) {
  cells.resize(headers_.size());
  rows_.push_back(std::move(cells));
}

std::string TextTable::render() const {
  std::vector<size_t> width(headers_.size());
  for (size_t c = 0; c < headers_.size(); ++c) {
    width[c] = display_width(headers_[c]);
    for (const auto& row : rows_) width[c] = std::max(width[c], display_width(row[c]));
  }
  auto pad = [](const std::string& s, size_t w, bool right) {
    const std::string fill(w - display_width(s), ' ');
    return right ? fill + s : s + fill;
  };
  std::string out;
  for (size_t c = 0; c < headers_.size(); ++c) out += (c ? "  " : "") + pad(headers_[c], width[c], false);
  out += "\n";
  for (size_t c = 0; c < headers_.size(); ++c) out += (c ? "  " : "") + std::string(width[c], '-');
  out += "\n";
  for (const auto& row : rows_) {
    for (size_t c = 0; c < row.size(); ++c) out += (c ? "  " : "") + pad(row[c], width[c], looks_numeric(row[c]));
    out += "\n";
  }
  return out;
}

std::string fixed(double value, int decimals) {
  std::string s = fmt::format("{:.{}f}", value, decimals);
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);
  return s;
}

std::string readable_number(double value) { return detail::readable(value); }

}  // namespace slender::io
