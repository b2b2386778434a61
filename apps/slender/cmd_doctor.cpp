// slender doctor: what a bug report needs — version, git revision, build type, where the data
// directory was found, and whether every shipped robot, scene and data file there loads.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "cli.hpp"
#include "slender/core/error.hpp"
#include "slender/io/experiment_csv.hpp"
#include "slender/io/friction_csv.hpp"
#include "slender/io/robot_file.hpp"
#include "slender/io/scene_file.hpp"
#include "slender/io/text_table.hpp"
#include "slender/planning/scene.hpp"
#include "version.hpp"

namespace slender::cli {

namespace {

namespace fs = std::filesystem;

#if defined(__clang__)
constexpr const char* kCompiler = "clang " __clang_version__;
#else
constexpr const char* kCompiler = "gcc " __VERSION__;
#endif

struct DoctorOptions {
  bool json = false;
};

struct FileCheck {
  std::string file;     ///< relative to the data directory
  std::string verdict;  ///< "ok" or what is wrong
  bool ok = false;
};

std::vector<fs::path> files_in(const fs::path& dir, const std::string& extension) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.is_regular_file() && entry.path().extension() == extension) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

// Runs `load` on a file; its exception's message is the verdict.
template <class Load>
FileCheck check_file(const fs::path& data, const fs::path& file, Load load) {
  FileCheck c{fs::relative(file, data).string(), "ok", true};
  try {
    load(file.string());
  } catch (const std::exception& e) {
    c.verdict = e.what();
    c.ok = false;
  }
  return c;
}

int doctor(const DoctorOptions& o, std::ostream& out) {
  const char* env = std::getenv("SLENDER_DATA_DIR");
  std::string data, data_error;
  try {
    data = io::data_directory();
  } catch (const Error& e) {
    data_error = e.what();
  }
  std::vector<FileCheck> checks;
  if (!data.empty()) {
    const fs::path dir(data);
    for (const auto& f : files_in(dir / "robots", ".yaml"))
      checks.push_back(check_file(dir, f, [](const std::string& p) { (void)io::load_robot(p); }));
    std::optional<model::RobotModel> robot;
    try {
      robot = io::load_robot(io::default_robot_path());
    } catch (const std::exception&) {
      // its row above says why
    }
    for (const auto& f : files_in(dir / "scenes", ".yaml"))
      checks.push_back(check_file(dir, f, [&robot](const std::string& p) {
        const auto scene = io::load_scene(p);
        if (robot) planning::check_robot_fits(scene, *robot);  // the default robot enters it
      }));
    for (const auto& f : files_in(dir / "data", ".csv"))
      checks.push_back(check_file(dir, f, [](const std::string& p) {
        if (fs::path(p).filename().string().rfind("friction", 0) == 0)
          (void)io::load_friction_csv(p);
        else
          (void)io::load_measurement_csv(p);
      }));
  }
  const bool ok = data_error.empty() && std::all_of(checks.begin(), checks.end(), [](const auto& c) { return c.ok; });
  if (o.json) {
    nlohmann::json j;
    j["schema"] = "slender.doctor/1";
    j["version"] = kVersion;
    j["git_revision"] = kGitRevision;
    j["build_type"] = kBuildType;
    j["compiler"] = kCompiler;
    j["slender_data_dir_env"] = env ? nlohmann::json(env) : nlohmann::json(nullptr);
    j["data_directory"] = data.empty() ? nlohmann::json(nullptr) : nlohmann::json(data);
    if (!data_error.empty()) j["data_directory_error"] = data_error;
    j["files"] = nlohmann::json::array();
    for (const auto& c : checks) j["files"].push_back({{"file", c.file}, {"ok", c.ok}, {"verdict", c.verdict}});
    j["ok"] = ok;
    write_json(out, j);
  } else {
    out << fmt::format("slender {} ({}), {} build, {}\n", kVersion, kGitRevision, kBuildType, kCompiler);
    out << fmt::format("SLENDER_DATA_DIR: {}\n", env ? env : "(not set)");
    out << "data directory:   " << (data.empty() ? "NOT FOUND: " + data_error : data) << "\n";
    if (!checks.empty()) {
      io::TextTable t({"file", "verdict"});
      for (const auto& c : checks) t.add_row({c.file, c.ok ? "ok" : "FAIL: " + c.verdict});
      out << "\n" << t.render();
    }
    out << (ok ? "\nEverything slender needs is in place.\n" : "\nSomething is wrong (above).\n");
  }
  return ok ? kExitDone : kExitAnswerNo;
}

}  // namespace

void register_doctor_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<DoctorOptions>();
  auto* cmd = app.add_subcommand("doctor",
                                 "What a bug report needs: version, git revision, build type, where the data directory "
                                 "was found, and whether every shipped robot, scene and data file there loads; exit 1 "
                                 "when one does not or the data directory is not found");
  cmd->add_flag("--json", o->json, "Write JSON to stdout instead of a table");
  cmd->callback([&action, o] { action = [o](std::ostream& out, std::ostream&) { return doctor(*o, out); }; });
}

}  // namespace slender::cli
