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

}  // namespace slender::io
