#pragma once
// Running the CLI from tests: the built `slender` executable (SLENDER_CLI_PATH), end to end, or
// cli::run() in this process, for the tests of parsing and messages (no process per case).
#include <sys/wait.h>
#include <wordexp.h>

#include <array>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "cli.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace slender::test {

struct CliRun {
  int exit_code = -1;
  std::string output;
};

/// Runs the CLI with `args`; output is stdout, or stdout and stderr with merge_stderr.
inline CliRun run_cli(const std::string& args, bool merge_stderr = false) {
  const std::string command =
      std::string("'") + SLENDER_CLI_PATH + "' " + args + (merge_stderr ? " 2>&1" : " 2>/dev/null");
  CliRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

/// Runs cli::run() in this process with `args` split as the shell would (quotes, no expansion of
/// commands or variables): stdout, or stdout and stderr in the order written with merge_stderr.
/// Arguments the shell would do more with (redirections, substitutions) go to run_cli instead.
inline CliRun run_in_process(const std::string& args, bool merge_stderr = false) {
  if (args.find_first_of("<>|&;$`") != std::string::npos) return run_cli(args, merge_stderr);
  wordexp_t words{};
  if (wordexp(args.c_str(), &words, WRDE_NOCMD | WRDE_UNDEF) != 0) {
    wordfree(&words);
    return run_cli(args, merge_stderr);
  }
  std::vector<const char*> argv{"slender"};
  for (size_t i = 0; i < words.we_wordc; ++i) argv.push_back(words.we_wordv[i]);
  std::ostringstream out, err;
  CliRun run;
  run.exit_code = cli::run(static_cast<int>(argv.size()), argv.data(), out, merge_stderr ? out : err);
  run.output = out.str();
  wordfree(&words);
  return run;
}

/// A malformed request: exit 2, and the message (stdout and stderr) says `text`.
inline void expect_refused(const std::string& args, const std::string& text) {
  const auto r = run_in_process(args, true);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
  EXPECT_THAT(r.output, ::testing::HasSubstr(text)) << args;
}

}  // namespace slender::test
