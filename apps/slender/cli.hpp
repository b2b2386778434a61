#pragma once
// The slender command line: shared options, input resolution and exit-code discipline.
// Exit codes: 0 done; 1 the computation ran and the answer is no; 2 the request is malformed.
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <type_traits>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "slender/core/paper.hpp"
#include "slender/core/types.hpp"
#include "slender/core/units.hpp"
#include "slender/io/progress.hpp"
#include "slender/io/staged_directory.hpp"
#include "slender/model/robot_model.hpp"
#include "slender/statics/statics_types.hpp"

namespace slender::cli {

inline constexpr int kExitDone = 0;
inline constexpr int kExitAnswerNo = 1;
inline constexpr int kExitBadRequest = 2;

/// Runs the command line; returns the exit code. Output goes to `out`, messages to `err`.
int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

/// What a subcommand's callback returns: its exit code (kExitDone or kExitAnswerNo).
using Action = std::function<int(std::ostream& out, std::ostream& err)>;

/// When `cmd` is chosen, `action` becomes `run(*options, out, err)` — or `run(*options, out)` for
/// a command with no messages. CLI11 calls back after parsing, so `options` is filled by then; it
/// is shared because the callback outlives the registering function.
template <class Options, class Run>
void on_chosen(CLI::App& cmd, Action& action, std::shared_ptr<Options> options, Run run) {
  cmd.callback([&action, options, run] {
    action = [options, run](std::ostream& out, std::ostream& err) {
      if constexpr (std::is_invocable_v<Run, const Options&, std::ostream&, std::ostream&>)
        return run(*options, out, err);
      else
        return run(*options, out);
    };
  });
}

/// Checks of numeric flags. Each refuses a value that is not a finite number (nan, inf, -inf,
/// 1e999) and names its range compactly ("> 0", "≥ 0.05", "1 to 41"), never as 309 digits of
/// DBL_MAX. run() also refuses a non-finite value of every floating-point flag, checked or not.
CLI::Validator positive();                      ///< > 0
CLI::Validator non_negative();                  ///< ≥ 0
CLI::Validator at_least(double lo);             ///< ≥ lo
CLI::Validator in_range(double lo, double hi);  ///< lo to hi, both included

/// Options every subcommand that works on a robot takes.
struct RobotOptions {
  std::string robot_path;  ///< empty: the default robot
  bool json = false;
};
void add_robot_options(CLI::App& app, RobotOptions& options);
model::RobotModel load_model(const RobotOptions& options);

/// --rig vertical|horizontal|file, the pose the validation rig holds the robot in (model-notes §5,
/// §7), into `rig` (a name io::parse_rig takes). The old --file-base is refused, naming --rig file.
void add_rig_option(CLI::App& app, std::string& rig);
/// --tension-floor SHARE: the displacement hold's motors keep each cable at or above this share of
/// its pretension (statics::solve_forward_taut); 0: cables may go slack.
void add_tension_floor_option(CLI::App& app, double& tension_floor);

/// A configuration as the user gives it.
struct ConfigurationOptions {
  std::string sections_deg;
  std::string joints_deg;
  std::string config_file;
  std::string shape;        ///< straight | cc
  double cc_radius_mm = units::m_to_mm(paper::kCcRadius);
};
void add_configuration_options(CLI::App& app, ConfigurationOptions& options);
/// Resolves the given options to joint coordinates q [rad]; straight when none is given.
/// @throws InvalidArgument / ParseError for a malformed or out-of-range configuration.
VectorX resolve_configuration(const model::RobotModel& model, const ConfigurationOptions& options);

/// Loads and friction, as the static solves take them.
struct LoadOptions {
  double payload_g = 0.0;
  std::string tool_force_n;    ///< "FX,FY,FZ" in W
  std::string tool_moment_nm;  ///< "MX,MY,MZ" in W
  std::string friction = "pull";
};
void add_load_options(CLI::App& app, LoadOptions& options);
/// A payload under the robot file's zero gravity weighs nothing: it is kept (the statics see its
/// mass) but has no effect, and `err` says so with a warning (docs/cli.md).
/// @throws InvalidArgument for a malformed vector or friction list.
statics::Load resolve_load(const model::RobotModel& model, const LoadOptions& options, std::ostream& err);
/// Warns on `err` that a payload (`what`: where it was given) weighs nothing under the robot
/// file's zero gravity, with what to do instead (`remedy`, may be empty).
void warn_if_weightless(const model::RobotModel& model, double payload_mass, const std::string& what,
                        const std::string& remedy, std::ostream& err);
std::vector<statics::FrictionDirection> resolve_friction(const model::RobotModel& model, const LoadOptions& options);

/// Writes JSON with a trailing newline.
void write_json(std::ostream& out, const nlohmann::json& j);
using io::write_text_file;

/// --progress and --quiet (io/progress.hpp).
void add_progress_options(CLI::App& app, io::ProgressOptions& options);

/// Registers every subcommand. Each sets `action` when it is chosen.
void register_robot_command(CLI::App& app, Action& action);
void register_check_command(CLI::App& app, Action& action);
void register_fk_command(CLI::App& app, Action& action);
void register_cables_command(CLI::App& app, Action& action);
void register_statics_command(CLI::App& app, Action& action);
void register_stiffness_command(CLI::App& app, Action& action);
void register_experiment_command(CLI::App& app, Action& action);
void register_navigate_command(CLI::App& app, Action& action);
void register_reach_command(CLI::App& app, Action& action);
void register_mission_command(CLI::App& app, Action& action);
void register_control_command(CLI::App& app, Action& action);
void register_fit_command(CLI::App& app, Action& action);
void register_export_command(CLI::App& app, Action& action);
void register_doctor_command(CLI::App& app, Action& action);
void register_view_command(CLI::App& app, Action& action);

}  // namespace slender::cli
