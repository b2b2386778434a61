#pragma once
// Shared by the `slender experiment ...` subcommands and `slender fit`: their common flags and the
// printing of a report. The library runs the experiments (io/experiment_run.hpp) and makes their
// reports (io/experiment_report.hpp); a single command prints one, `experiment all` files them.
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

#include "cli.hpp"
#include "slender/io/experiment_report.hpp"
#include "slender/io/experiment_run.hpp"

namespace slender::cli::experiment {

namespace fs = std::filesystem;

/// What one experiment produced (io/experiment_report.hpp makes it).
using Report = io::ExperimentReport;

/// Options every experiment takes: --robot, --json, --out (and --rig where a base pose matters).
struct CommonOptions {
  RobotOptions robot;
  std::string out_dir = "out/experiments";
  std::string rig_name = "vertical";
  /// Where the experiment runs, as the library takes it.
  io::ExperimentRig rig() const { return {robot.robot_path, io::parse_rig(rig_name, "--rig"), out_dir}; }
};
void add_common_options(CLI::App& cmd, CommonOptions& options, bool base_option);

/// Says on err which files the run wrote besides its plots (report.written).
void say_written(const Report& report, std::ostream& err);
/// Writes the report's plots into dir and says so on err.
void write_plots(Report& report, const fs::path& dir, std::ostream& err);
/// Prints the table or the JSON; on failure also the message to err. Returns the exit code.
int finish(const Report& report, bool json, std::ostream& out, std::ostream& err);

/// An experiment subcommand's options: the common ones and the library's request.
template <typename Experiment>
struct Request {
  CommonOptions common;
  Experiment experiment;
};

/// The action of an experiment subcommand: run it (`run(rig, experiment)`), say what it wrote,
/// write its plots (unless it writes a synthetic file instead), print it.
template <typename Experiment, typename Run>
Action experiment_action(std::shared_ptr<Request<Experiment>> request, Run run) {
  return [request, run](std::ostream& out, std::ostream& err) {
    Report report = run(request->common.rig(), request->experiment);
    say_written(report, err);
    bool synthetic = false;
    if constexpr (requires { request->experiment.synthetic; }) synthetic = !request->experiment.synthetic.file.empty();
    if (!synthetic) write_plots(report, io::create_output_directory(request->common.out_dir), err);
    return finish(report, request->common.robot.json, out, err);
  };
}

/// --write-synthetic FILE --noise-mm S [--noise-deg S] --seed N --perturb NAME=SCALE,...
void add_synthetic_options(CLI::App& cmd, io::SyntheticOptions& options, bool heading_noise);

void register_friction(CLI::App& experiment, Action& action);
void register_section(CLI::App& experiment, Action& action);
void register_cc(CLI::App& experiment, Action& action);
void register_stiffness(CLI::App& experiment, Action& action);
void register_all(CLI::App& experiment, Action& action);

}  // namespace slender::cli::experiment
