#include "slender/io/staged_directory.hpp"

#include <unistd.h>

#include <fstream>

#include <fmt/format.h>

#include "slender/core/error.hpp"

namespace slender::io {

namespace fs = std::filesystem;

namespace {
// "out/mission/" and "out/mission" are the same directory; "." is the working directory by name.
fs::path without_trailing_separator(const fs::path& p) {
  fs::path n = fs::absolute(p).lexically_normal();
  if (n.filename().empty() && n.has_parent_path()) n = n.parent_path();
  return n;
}

// What may be replaced: nothing there, an empty directory, or an earlier run's (it has `marker`).
void check_replaceable(const fs::path& dir, const std::string& marker, const std::string& what) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec))
    throw InvalidArgument(fmt::format("{} '{}' exists and is not a directory", what, dir.string()));
  if (fs::is_empty(dir, ec) || fs::exists(dir / marker, ec)) return;
  throw InvalidArgument(fmt::format("{} '{}' holds files of something else (no {}): it would be replaced; give a new "
                                    "or empty directory, or an earlier run's",
                                    what, dir.string(), marker));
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

StagedDirectory::StagedDirectory(const fs::path& target, const std::string& marker, const std::string& what)
    : target_(without_trailing_separator(target)) {
  if (!target_.has_parent_path() || target_ == target_.root_path())
    throw InvalidArgument(fmt::format("{} '{}': give a directory below the root", what, target.string()));
  check_replaceable(target_, marker, what);
  check_replaceable(beside(target_, ".partial"), marker, what);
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
  partial_ = partial;
  return partial;
}

std::string StagedDirectory::partial_message() const {
  std::error_code ec;
  return fmt::format("the partial outputs are in {}/ ({}/ {})", partial_.string(), target_.string(),
                     fs::exists(target_, ec) ? "holds an earlier run, left as it was" : "not written");
}

void write_text_file(const fs::path& path, const std::string& text) {
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  std::ofstream file(path, std::ios::binary);
  file << text;
  file.close();
  if (!file) throw InvalidArgument(fmt::format("cannot write '{}'", path.string()));
}

fs::path create_output_directory(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw Error(fmt::format("cannot create the output directory '{}': {}", dir, ec ? ec.message() : "not a directory"));
  return fs::path(dir);
}

}  // namespace slender::io
