#pragma once
/// `slender doctor`'s work and report: whether every shipped robot, scene and data file of the
/// data directory loads, and what a bug report needs to say about the build (docs/cli.md).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace slender::io {

/// Whether a file of the data directory loads.
enum class FileStatus {
  Loads,  ///< it loads (a scene: and the default robot fits it)
  Fails,  ///< its loader refused it: the verdict is the loader's message
};

/// One file of the data directory and whether it loads.
struct DataFileCheck {
  std::string file;     ///< relative to the data directory
  std::string verdict;  ///< "ok" or what is wrong (the loader's message)
  FileStatus status = FileStatus::Fails;
  bool is_ok() const { return status == FileStatus::Loads; }
};

/// Loads every robots/*.yaml, scenes/*.yaml (and checks that the default robot fits each scene)
/// and data/*.csv (friction*.csv as friction tests, the rest as measurements) under `dir`, in
/// file-name order within each folder. Never throws for a bad file: its row says why.
std::vector<DataFileCheck> check_data_files(const std::filesystem::path& dir);

/// What `slender doctor` reports. The build's fields are the front end's to fill in: the library
/// does not know how it was compiled into it.
struct DoctorReport {
  std::string version;
  std::string git_revision;
  std::string build_type;
  std::string compiler;
  std::optional<std::string> data_dir_env;  ///< SLENDER_DATA_DIR, when set
  std::string data_directory;               ///< empty when not found
  std::string data_directory_error;         ///< why it was not found
  std::vector<DataFileCheck> files;
  /// The data directory was found and every file in it loads.
  bool is_ok() const;
};

/// Schema "slender.doctor/1".
nlohmann::json doctor_to_json(const DoctorReport& report);
/// The build line, the data directory, a table of the files, and the verdict.
std::string doctor_text(const DoctorReport& report);

}  // namespace slender::io
