#pragma once
// The per-cycle controller's side of `slender control` (cmd_control_cycle.cpp): the flags every
// per-cycle run takes, the hold and the insertion played forward or back, the replay of a log.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "planning_support.hpp"
#include "slender/control/closed_loop.hpp"
#include "slender/control/reference.hpp"
#include "slender/control/safety.hpp"
#include "slender/planning/placement.hpp"

namespace slender::cli {

/// The per-cycle run's settings as the user gives them.
struct CycleFlags {
  double period_us = control::CycleControllerOptions{}.period * 1e6;
  int slow_every = control::CycleControllerOptions{}.slow_every;
  double max_speed_mm_s = control::CycleControllerOptions{}.max_speed * 1e3;
  double tool_limit_mm = 2.0;  ///< the mission's criterion: the tool this close to the plan's at every solve
  double hold_s = 2.0;         ///< insert/retract: the hold at the end of the play [s]
  int log_every = 1;           ///< a row of the cycle log every this many cycles
  std::uint64_t seed = 1;
  double marker_noise_mm = 0.0;
  std::string spares = "position";  ///< tension | position: how each section's spare cable is commanded
  std::string target = "loaded";    ///< insert/retract: loaded | even, what the markers are steered to
  std::string correction = control::to_string(control::CycleControllerOptions{}.correction_map);  ///< statics | kinematic
  double load_cell_floor = control::CycleControllerOptions{}.load_cell_floor;
  double backoff_growth = control::CycleControllerOptions{}.backoff_growth;
  std::string out_dir;
  // The safety supervisor (docs/safety.md): on with --safety or any of the flags after it.
  bool safety = false;
  std::string motor_limits;          ///< a motor-limits file (YAML); "": the defaults from the robot file
  std::vector<std::string> faults;   ///< KIND@TIME_S[:key=value,...] (sim/faults.hpp)
  double estop_at_s = -1.0;          ///< the e-stop asked for at this time [s]; < 0: never
  int stale_cycles = control::SafetyOptions{}.stale_cycles;
  double hold_after_trip_s = 0.5;
  bool supervised() const { return safety || !motor_limits.empty() || !faults.empty() || estop_at_s >= 0.0; }
};
void add_cycle_flags(CLI::App& app, CycleFlags& flags, bool play);

/// The controller's options from the loop's (shape correction), the cycle flags and the payload
/// its statics assumes [kg].
control::CycleControllerOptions cycle_options(const control::ClosedLoopOptions& loop, const CycleFlags& flags,
                                              double payload_mass);

/// `control hold --loop cycle`: the shape held for `slow_updates` slow-loop updates.
int control_hold_cycle(const model::RobotModel& model, const kinematics::SectionConfiguration& configuration,
                       const statics::Load& load, const std::vector<statics::FrictionDirection>& directions,
                       const control::ClosedLoopOptions& loop, int slow_updates, const CycleFlags& flags, bool json,
                       std::ostream& out, std::ostream& err);

/// `control insert --loop cycle` and `control retract`: the plan played at `slow_updates` slow
/// updates per step, then held.
/// `placement` (insert only, or null): the tool's moves over the patch, played after the plan.
int control_play_cycle(const planning::InsertionPlanner& planner, const planning::InsertionResult& plan,
                       control::PlayDirection direction, double from_feed, const control::ClosedLoopOptions& loop,
                       int slow_updates, const CycleFlags& flags, bool json, std::ostream& out, std::ostream& err,
                       const planning::Placement* placement = nullptr);

/// Registers `control replay LOG` under `control`.
void register_control_replay(CLI::App& control, Action& action);

}  // namespace slender::cli
