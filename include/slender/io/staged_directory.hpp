#pragma once
/// An output directory written whole or marked partial: files go to a temporary folder beside it,
/// renamed into place when the run succeeds; a failed run's folder is kept as DIR.partial (an
/// earlier DIR.partial replaced), and an earlier complete DIR is left as it was. A run that ends in
/// an exception (a bad request, a file that cannot be written) leaves nothing behind. The CLI's
/// `mission --out` and `navigate --out` write through it; a Python module or the viewer can too.
#include <filesystem>
#include <string>

namespace slender::io {

class StagedDirectory {
 public:
  /// Creates the temporary folder beside `target`. An existing `target` (or `target`.partial) is
  /// only ever replaced when it is empty or holds `marker`, the file every run writes (an earlier
  /// run's outputs): `--out .` or `--out ~` is refused, never emptied. `what` names the directory
  /// in the messages ("--out": the flag it came from).
  /// @throws InvalidArgument naming the folder when it is something else or cannot be created.
  StagedDirectory(const std::filesystem::path& target, const std::string& marker, const std::string& what = "--out");
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;
  /// Removes the temporary folder unless commit() or keep_partial() moved it.
  ~StagedDirectory();

  /// Where to write.
  const std::filesystem::path& path() const { return staging_; }
  /// The directory the outputs are for.
  const std::filesystem::path& target() const { return target_; }
  /// Success: the folder replaces `target`. @throws InvalidArgument when it cannot be renamed.
  void commit();
  /// Failure: the folder becomes `target`.partial, which is returned.
  std::filesystem::path keep_partial();
  /// After keep_partial(): where the partial outputs are and what became of an earlier `target`.
  std::string partial_message() const;

 private:
  std::filesystem::path target_, staging_, partial_;
  bool done_ = false;
};

/// Writes a whole file, creating its directory.
/// @throws InvalidArgument naming the path when it cannot be written.
void write_text_file(const std::filesystem::path& path, const std::string& text);

/// Creates a directory (and its parents) and returns it.
/// @throws Error naming it when it cannot be created or is not a directory.
std::filesystem::path create_output_directory(const std::string& dir);

}  // namespace slender::io
