#include "staged_directory.hpp"

#include <unistd.h>

#include <fmt/format.h>

#include "slender/core/error.hpp"

namespace slender::cli {

namespace fs = std::filesystem;

namespace {
// "out/mission/" and "out/mission" are the same directory.
fs::path without_trailing_separator(const fs::path& p) {
  fs::path n = p.lexically_normal();
  if (n.filename().empty() && n.has_parent_path()) n = n.parent_path();
  return n;
}

fs::path beside(const fs::path& target, const std::string& suffix) {
  return target.parent_path() / (target.filename().string() + suffix);
}

void replace(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::remove_all(to, ec);
  if (ec) throw InvalidArgument(fmt::format("cannot remove the earlier '{}': {}", to.string(), ec.message()));
  fs::rename(from, to, ec);
  if (ec) throw InvalidArgument(fmt::format("cannot rename '{}' to '{}': {}", from.string(), to.string(), ec.message()));
}
}  // namespace

StagedDirectory::StagedDirectory(const fs::path& target) : target_(without_trailing_separator(target)) {
  staging_ = beside(target_, fmt::format(".tmp-{}", getpid()));
  std::error_code ec;
  fs::remove_all(staging_, ec);
  fs::create_directories(staging_, ec);
  if (ec) throw InvalidArgument(fmt::format("cannot create '{}': {}", staging_.string(), ec.message()));
}

StagedDirectory::~StagedDirectory() {
  if (done_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void StagedDirectory::commit() {
  replace(staging_, target_);
  done_ = true;
}

fs::path StagedDirectory::keep_partial() {
  const fs::path partial = beside(target_, ".partial");
  replace(staging_, partial);
  done_ = true;
  return partial;
}

}  // namespace slender::cli
