// libFuzzer target: the configuration file reader (io::load_configuration_file, YAML or JSON with
// sections_deg or joints_deg) on robots/aeroengine-16dof.yaml. It reads only from a path, so
// each input is written to one temporary file first. A slender::Error is the expected answer to
// bad input; anything else is a finding.
#include <cstdio>
#include <cstdlib>
#include <unistd.h>

#include "fuzz_support.hpp"
#include "slender/core/error.hpp"
#include "slender/io/configuration_input.hpp"

namespace {
const std::string& scratch_path() {
  static const std::string path = [] {
    char name[] = "/tmp/slender-fuzz-configuration-XXXXXX";
    const int fd = mkstemp(name);
    if (fd < 0) std::abort();
    close(fd);
    std::atexit([] { std::remove(scratch_path().c_str()); });
    return std::string(name);
  }();
  return path;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const slender::model::RobotModel& model = slender::fuzz::shipped_robot(0);
  const std::string& path = scratch_path();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  try {
    (void)slender::io::load_configuration_file(model, path);
  } catch (const slender::Error&) {
  }
  return 0;
}
