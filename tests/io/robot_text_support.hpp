#pragma once
// Robot-file texts for the key tests: a shipped file with extra keys on its first backbone line,
// and the message a text's parse fails with.
#include <string>

#include <gtest/gtest.h>

#include "slender/io/robot_file.hpp"
#include "test_support.hpp"

namespace slender::io::test_text {

/// The shipped robot file `file` (under the source tree) with its first backbone map given
/// `extra` keys before its closing brace.
inline std::string with_backbone_keys(const std::string& file, const std::string& extra) {
  std::string text = test::read_file(test::source_path(file));
  const auto map = text.find("backbone: {");
  const auto at = map == std::string::npos ? map : text.find('}', map);
  EXPECT_NE(at, std::string::npos) << file;
  if (at != std::string::npos) text.insert(at, extra);
  return text;
}

/// The message the text's parse (as "bad.yaml") fails with; a test failure when it parses.
inline std::string error_of(const std::string& text) {
  try {
    (void)parse_robot(text, "bad.yaml");
  } catch (const std::exception& e) {
    return e.what();
  }
  ADD_FAILURE() << "the file parsed";
  return "";
}

}  // namespace slender::io::test_text
