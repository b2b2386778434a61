// Where the data files (robots/, scenes/, data/) are found.
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "io/detail/yaml_reader.hpp"
#include "slender/core/error.hpp"
#include "slender/io/robot_file.hpp"

namespace slender::io {

namespace {
namespace fs = std::filesystem;
constexpr const char* kDefaultRobotFile = "robots/aeroengine-16dof.yaml";
}  // namespace

std::string data_directory() {
  std::vector<std::string> tried;
  const auto holds_default = [](const fs::path& dir) {
    std::error_code ec;
    return fs::is_regular_file(dir / kDefaultRobotFile, ec);
  };
  if (const char* env = std::getenv("SLENDER_DATA_DIR"); env != nullptr && *env != '\0') {
    if (holds_default(env)) return env;
    tried.push_back(fmt::format("$SLENDER_DATA_DIR ({})", env));
  }
#ifdef SLENDER_SOURCE_DIR_FALLBACK
  if (holds_default(SLENDER_SOURCE_DIR_FALLBACK)) return SLENDER_SOURCE_DIR_FALLBACK;
  tried.push_back(fmt::format("the source tree ({})", SLENDER_SOURCE_DIR_FALLBACK));
#endif
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path share = (exe.parent_path() / ".." / "share" / "slender").lexically_normal();
    if (holds_default(share)) return share.string();
    tried.push_back(fmt::format("the install prefix ({})", share.string()));
  }
  throw Error(fmt::format("cannot find slender's data directory (the one holding {}); looked in {}. Set "
                          "SLENDER_DATA_DIR to it.",
                          kDefaultRobotFile, tried.empty() ? std::string("nowhere") : detail::join(tried)));
}

std::string default_robot_path() { return (fs::path(data_directory()) / kDefaultRobotFile).string(); }

}  // namespace slender::io
