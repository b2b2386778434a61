#pragma once
// Shared by the `slender experiment ...` subcommands and `slender fit`: a report per experiment
// (table, JSON, plots) that a single command prints and `experiment all` files into a directory.
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "slender/calibration/experiments.hpp"
#include "slender/calibration/parameter_fit.hpp"
#include "slender/io/experiment_report.hpp"
#include "slender/model/robot_description.hpp"

namespace slender::cli::experiment {

namespace fs = std::filesystem;

/// What one experiment produced (io/experiment_report.hpp makes it).
using Report = io::ExperimentReport;

/// Options every experiment takes: --robot, --json, --out (and --file-base where a base pose matters).
struct CommonOptions {
  RobotOptions robot;
  std::string out_dir = "out/experiments";
  bool file_base = false;
};
void add_common_options(CLI::App& cmd, CommonOptions& options, bool base_option);

/// The robot file's description (--robot or the default) and its path.
model::RobotDescription load_description(const RobotOptions& options, std::string* path = nullptr);
/// The base of the rigs: model-notes §5's test rig, or the robot file's with --file-base.
model::PoseDescription rig_base(const CommonOptions& options, const model::RobotDescription& robot);
/// What a report states of where it ran: the robot, its path, the base, the plots' directory.
io::ExperimentSetting setting_of(const CommonOptions& options, const model::RobotDescription& robot,
                                 const std::string& robot_path);

/// Creates a directory. @throws Error when it cannot be created.
fs::path prepare_out_dir(const std::string& dir);
/// data/<name> in slender's data directory.
std::string default_data_path(const std::string& name);

/// Writes the report's plots into dir, records their paths in report.json["plots"], says so on err.
void write_plots(Report& report, const fs::path& dir, std::ostream& err);
/// Prints the table or the JSON; on failure also the message to err. Returns the exit code.
int finish(const Report& report, bool json, std::ostream& out, std::ostream& err);

/// The action of a test ii–iv subcommand: make its report, write its plots (unless it writes a
/// synthetic file instead), print it. `make_report(request, err)` returns the Report.
template <typename Request, typename MakeReport>
Action experiment_action(std::shared_ptr<Request> request, MakeReport make_report) {
  return [request, make_report](std::ostream& out, std::ostream& err) {
    Report report = make_report(*request, err);
    if (request->synthetic.file.empty()) write_plots(report, prepare_out_dir(request->common.out_dir), err);
    return finish(report, request->common.robot.json, out, err);
  };
}

/// --write-synthetic FILE --noise-mm S [--noise-deg S] --seed N --perturb NAME=SCALE,...
struct SyntheticOptions {
  std::string file;  ///< empty: no synthetic file
  double noise_mm = 0.05;
  double noise_deg = 0.1;
  std::uint64_t seed = 1;
  std::string perturb;  ///< e.g. "cable_EA=0.8,mu=1.3"
};
void add_synthetic_options(CLI::App& cmd, SyntheticOptions& options, bool heading_noise);
/// Writes a synthetic measurement file (its CSV text) and says so on err, with its `samples` count
/// and what they are ("disk centres").
void write_synthetic(const SyntheticOptions& options, const std::string& csv, size_t samples, const std::string& what,
                     std::ostream& err);
/// The command that remakes a synthetic file: "slender experiment " + `test` (the test and its
/// own flags), then --file-base, --write-synthetic, the noise (--noise-deg with `heading_noise`),
/// --seed and --perturb as given.
std::string synthetic_command(const std::string& test, const CommonOptions& common, const SyntheticOptions& options,
                              bool heading_noise);

// The experiments. Each returns its report; files it must write besides plots (a synthetic data
// set, a robot) it writes itself and names on err.
struct FrictionRequest {
  CommonOptions common;
  std::string data_path;    ///< empty: data/friction-test-i.csv
  std::string write_robot;  ///< empty: none
};
Report run_friction(const FrictionRequest& request, std::ostream& err);

struct SectionRequest {
  CommonOptions common;
  std::string measured;
  int steps = 9;
  bool steps_given = false;
  double payload_g = paper::kSectionTestPayloadG;
  SyntheticOptions synthetic;
};
Report run_section(const SectionRequest& request, std::ostream& err);

struct CcRequest {
  CommonOptions common;
  std::string measured;
  double radius_mm = units::m_to_mm(calibration::CcTestOptions{}.radius);
  double payload_g = units::kg_to_g(calibration::CcTestOptions{}.payload_mass);
  SyntheticOptions synthetic;
};
Report run_cc(const CcRequest& request, std::ostream& err);

struct StiffnessRequest {
  CommonOptions common;
  std::string measured;
  double radius_mm = units::m_to_mm(calibration::StiffnessTestOptions{}.cc_radius);
  std::string payloads_g = stiffness_test_payloads_text();
  SyntheticOptions synthetic;
};
Report run_stiffness(const StiffnessRequest& request, std::ostream& err);

void register_friction(CLI::App& experiment, Action& action);
void register_section(CLI::App& experiment, Action& action);
void register_cc(CLI::App& experiment, Action& action);
void register_stiffness(CLI::App& experiment, Action& action);
void register_all(CLI::App& experiment, Action& action);

}  // namespace slender::cli::experiment
