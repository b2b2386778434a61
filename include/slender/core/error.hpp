#pragma once
/// Error types. Bad input from a user is an exception (a subclass of slender::Error);
/// a solver that fails returns a result with a status instead; a broken internal
/// invariant is an assertion (SLENDER_ASSERT / SLENDER_DEMAND).
#include <stdexcept>
#include <string>

namespace slender {

/// Base of every exception slender throws for bad input.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A function argument or a description value is out of range or inconsistent.
class InvalidArgument : public Error {
 public:
  using Error::Error;
};

/// A file could not be parsed or holds a bad value. The message names file, line and key.
class ParseError : public Error {
 public:
  ParseError(std::string file, int line, std::string key, const std::string& what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
};

namespace detail {
[[noreturn]] void demand_failed(const char* condition, const char* file, int line, const char* message);
}  // namespace detail

}  // namespace slender

/// Always-on invariant check: aborts with file:line. Not for user input.
#define SLENDER_DEMAND(condition, message)                                                \
  do {                                                                                     \
    if (!(condition)) ::slender::detail::demand_failed(#condition, __FILE__, __LINE__, message); \
  } while (false)

#ifdef NDEBUG
#define SLENDER_ASSERT(condition, message) ((void)0)
#else
#define SLENDER_ASSERT(condition, message) SLENDER_DEMAND(condition, message)
#endif
