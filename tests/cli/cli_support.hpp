#pragma once
// Running the built `slender` executable (SLENDER_CLI_PATH) from tests.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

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

/// A malformed request: exit 2, and the message (stdout and stderr) says `text`.
inline void expect_refused(const std::string& args, const std::string& text) {
  const auto r = run_cli(args, true);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
  EXPECT_THAT(r.output, ::testing::HasSubstr(text)) << args;
}

}  // namespace slender::test
