#pragma once
/// The per-cycle controller's logs and reports (docs/control.md, "Logs and replay"):
/// - the cycle log, CSV, one row per cycle: the controller's whole input (reference, encoders,
///   load cells, markers) and its commands (mode and speed per motor unit), every number written
///   as the shortest text that reads back to the same double, so that `control replay` can feed
///   the inputs again and compare the commands bit for bit;
/// - its sidecar JSON (schema "slender.cycle-log/1"): the robot, the controller's options, the
///   slow loop's updates, the run's summary;
/// - the run's report (schema "slender.control-cycle/1"), as text, and its plot.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "slender/control/cycle_controller.hpp"
#include "slender/model/robot_model.hpp"
#include "slender/sim/lockstep.hpp"

namespace slender::io {

/// Writes the cycle log as the run goes.
class CycleLogWriter {
 public:
  /// @param every a row every this many cycles (1: every cycle, what a replay needs).
  /// @throws Error when the file cannot be written.
  CycleLogWriter(const model::RobotModel& model, int markers, const std::filesystem::path& csv, int every = 1);
  void write(const sim::CycleRecord& record);
  /// The slow steps seen so far, as the sidecar's "slow_steps".
  const nlohmann::json& slow_steps() const { return slow_steps_; }
  int every() const { return every_; }

 private:
  const model::RobotModel& model_;
  std::ofstream out_;
  std::filesystem::path path_;
  int markers_, every_;
  nlohmann::json slow_steps_ = nlohmann::json::array();
  std::string line_;
};

/// The controller's options as JSON, and back (the sidecar's "controller").
nlohmann::json cycle_options_to_json(const control::CycleControllerOptions& options);
/// @throws ParseError naming `file` and the key.
control::CycleControllerOptions cycle_options_from_json(const nlohmann::json& j, const std::string& file);

/// A cycle log read back: per row its input and the commands it logged.
struct CycleLog {
  std::vector<std::int64_t> cycle;
  std::vector<bool> slow;
  std::vector<control::ControlInput> inputs;
  std::vector<std::vector<control::MotorCommand>> commands;  ///< mode and velocity only
};
/// Reads a cycle log written by CycleLogWriter for `model`'s cables and `markers` markers.
/// @throws ParseError with file, line and column for a malformed row.
CycleLog read_cycle_log(const model::RobotModel& model, int markers, const std::filesystem::path& csv);

/// The run's report (schema "slender.control-cycle/1"): `command` (hold, insert, retract), status,
/// the stretches' worst tool errors, peak tension, slack and rated-load findings, the controller's
/// diagnostics, the sample of truth at every solve.
nlohmann::json lockstep_to_json(const model::RobotModel& model, const std::string& command,
                                const control::CycleControllerOptions& options, const sim::LockstepResult& result,
                                double tool_limit);
std::string lockstep_to_text(const std::string& command, const control::CycleControllerOptions& options,
                             const sim::LockstepResult& result, double tool_limit);
/// The true tool error and the controller's marker error against simulated time.
std::string lockstep_to_svg(const std::string& title, const sim::LockstepResult& result, double tool_limit);

}  // namespace slender::io
