// slender doctor: what a bug report needs — version, git revision, build type, where the data
// directory was found, and whether every shipped robot, scene and data file there loads.
#include <cstdlib>

#include "cli.hpp"
#include "slender/core/error.hpp"
#include "slender/io/data_check.hpp"
#include "slender/io/robot_file.hpp"
#include "version.hpp"

namespace slender::cli {

namespace {

#if defined(__clang__)
constexpr const char* kCompiler = "clang " __clang_version__;
#else
constexpr const char* kCompiler = "gcc " __VERSION__;
#endif

struct DoctorOptions {
  bool json = false;
};

int doctor(const DoctorOptions& o, std::ostream& out) {
  io::DoctorReport r{kVersion, kGitRevision, kBuildType, kCompiler, {}, {}, {}, {}};
  if (const char* env = std::getenv("SLENDER_DATA_DIR")) r.data_dir_env = env;
  try {
    r.data_directory = io::data_directory();
  } catch (const Error& e) {
    r.data_directory_error = e.what();
  }
  if (!r.data_directory.empty()) r.files = io::check_data_files(r.data_directory);
  if (o.json)
    write_json(out, io::doctor_to_json(r));
  else
    out << io::doctor_text(r);
  return r.is_ok() ? kExitDone : kExitAnswerNo;
}

}  // namespace

void register_doctor_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<DoctorOptions>();
  auto* cmd = app.add_subcommand("doctor",
                                 "What a bug report needs: version, git revision, build type, where the data directory "
                                 "was found, and whether every shipped robot, scene and data file there loads; exit 1 "
                                 "when one does not or the data directory is not found");
  cmd->add_flag("--json", o->json, "Write JSON to stdout instead of a table");
  on_chosen(*cmd, action, o, doctor);
}

}  // namespace slender::cli
