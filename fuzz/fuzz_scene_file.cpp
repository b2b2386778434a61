// libFuzzer target: the scene file reader (io::parse_scene: YAML, schema, validate_scene()).
// A slender::Error is the expected answer to bad input; anything else is a finding.
#include "fuzz_support.hpp"
#include "slender/core/error.hpp"
#include "slender/io/scene_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = slender::fuzz::text_of(data, size);
  try {
    const slender::planning::Scene scene = slender::io::parse_scene(text, "fuzz.yaml");
    (void)scene;
  } catch (const slender::Error&) {
  }
  return 0;
}
