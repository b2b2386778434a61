#pragma once
/// A plain-text table for the CLI's human output: right-aligned numbers, a header rule.
#include <string>
#include <vector>

namespace slender::io {

class TextTable {
 public:
  explicit TextTable(std::vector<std::string> headers);
  void add_row(std::vector<std::string> cells);
  std::string render() const;

 private:
  std::vector<std::string> headers_;
  std::vector<std::vector<std::string>> rows_;
};

/// Fixed-point number with `decimals` digits; "-0.000" is printed as "0.000".
std::string fixed(double value, int decimals);

/// A number for a message as a person writes it: the shortest exact text when it is short (0.05,
/// 1, 1e-06, 1000000), else 4 significant digits (1.797e+308, not 309 digits). The files' readers
/// name their values the same way.
std::string readable_number(double value);

}  // namespace slender::io
