// libFuzzer target: the robot file reader (io::parse_robot: YAML, schema, ranges, compile()).
// A slender::Error (ParseError, InvalidArgument) is the expected answer to bad input; any other
// exception, a crash, a hang or a sanitizer report is a finding.
#include "fuzz_support.hpp"
#include "slender/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = slender::fuzz::text_of(data, size);
  try {
    const slender::model::RobotModel model = slender::io::parse_robot(text, "fuzz.yaml");
    (void)model;
  } catch (const slender::Error&) {
  }
  return 0;
}
