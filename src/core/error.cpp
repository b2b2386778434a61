#include "slender/core/error.hpp"

#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>

namespace slender {

namespace {
std::string parse_message(const std::string& file, int line, const std::string& key, const std::string& what) {
  std::string where = file.empty() ? std::string("<input>") : file;
  if (line > 0) where += fmt::format(":{}", line);
  if (!key.empty()) where += fmt::format(": key '{}'", key);
  return fmt::format("{}: {}", where, what);
}
}  // namespace

ParseError::ParseError(std::string file, int line, std::string key, const std::string& what)
    : Error(parse_message(file, line, key, what)), file_(std::move(file)), line_(line), key_(std::move(key)) {}

namespace detail {
void demand_failed(const char* condition, const char* file, int line, const char* message) {
  std::fprintf(stderr, "slender: internal error at %s:%d: %s (%s)\n", file, line, message, condition);
  std::abort();
}
}  // namespace detail

}  // namespace slender
