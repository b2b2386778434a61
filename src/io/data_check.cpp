#include "slender/io/data_check.hpp"

#include <algorithm>
#include <exception>

#include <fmt/format.h>

#include "slender/io/experiment_csv.hpp"
#include "slender/io/friction_csv.hpp"
#include "slender/io/robot_file.hpp"
#include "slender/io/scene_file.hpp"
#include "slender/io/text_table.hpp"
#include "slender/planning/scene.hpp"

namespace slender::io {

namespace {

namespace fs = std::filesystem;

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
DataFileCheck check_file(const fs::path& data, const fs::path& file, Load load) {
  DataFileCheck c{fs::relative(file, data).string(), "ok", FileStatus::Loads};
  try {
    load(file.string());
  } catch (const std::exception& e) {
    c.verdict = e.what();
    c.status = FileStatus::Fails;
  }
  return c;
}

}  // namespace

std::vector<DataFileCheck> check_data_files(const std::filesystem::path& dir) {
  std::vector<DataFileCheck> checks;
  for (const auto& f : files_in(dir / "robots", ".yaml"))
    checks.push_back(check_file(dir, f, [](const std::string& p) { (void)load_robot(p); }));
  std::optional<model::RobotModel> robot;
  try {
    robot = load_robot(default_robot_path());
  } catch (const std::exception&) {
    // its row above says why
  }
  for (const auto& f : files_in(dir / "scenes", ".yaml"))
    checks.push_back(check_file(dir, f, [&robot](const std::string& p) {
      const auto scene = load_scene(p);
      if (robot) planning::check_robot_fits(scene, *robot);  // the default robot enters it
    }));
  for (const auto& f : files_in(dir / "data", ".csv"))
    checks.push_back(check_file(dir, f, [](const std::string& p) {
      if (fs::path(p).filename().string().rfind("friction", 0) == 0)
        (void)load_friction_csv(p);
      else
        (void)load_measurement_csv(p);
    }));
  return checks;
}

bool DoctorReport::is_ok() const {
  return data_directory_error.empty() && std::all_of(files.begin(), files.end(), [](const auto& c) { return c.is_ok(); });
}

nlohmann::json doctor_to_json(const DoctorReport& r) {
  nlohmann::json j;
  j["schema"] = "slender.doctor/1";
  j["version"] = r.version;
  j["git_revision"] = r.git_revision;
  j["build_type"] = r.build_type;
  j["compiler"] = r.compiler;
  j["slender_data_dir_env"] = r.data_dir_env ? nlohmann::json(*r.data_dir_env) : nlohmann::json(nullptr);
  j["data_directory"] = r.data_directory.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.data_directory);
  if (!r.data_directory_error.empty()) j["data_directory_error"] = r.data_directory_error;
  j["files"] = nlohmann::json::array();
  for (const auto& c : r.files) j["files"].push_back({{"file", c.file}, {"ok", c.is_ok()}, {"verdict", c.verdict}});
  j["ok"] = r.is_ok();
  return j;
}

std::string doctor_text(const DoctorReport& r) {
  std::string text = fmt::format("slender {} ({}), {} build, {}\n", r.version, r.git_revision, r.build_type, r.compiler);
  text += fmt::format("SLENDER_DATA_DIR: {}\n", r.data_dir_env ? *r.data_dir_env : "(not set)");
  text += "data directory:   " + (r.data_directory.empty() ? "NOT FOUND: " + r.data_directory_error : r.data_directory) + "\n";
  if (!r.files.empty()) {
    TextTable t({"file", "verdict"});
    for (const auto& c : r.files) t.add_row({c.file, c.is_ok() ? "ok" : "FAIL: " + c.verdict});
    text += "\n" + t.render();
  }
  text += r.is_ok() ? "\nEverything slender needs is in place.\n" : "\nSomething is wrong (above).\n";
  return text;
}

}  // namespace slender::io
