#pragma once
/// The controller and the simulated pack in lock-step simulated time: per cycle the pack's
/// sensors are read into the controller's input, the slow loop runs at its fixed cycles, update()
/// commands the units, and the pack advances one period. At every solve of the arm the truth is
/// judged against the reference: the tool against the reference's tool target
/// (ReferenceSource::tool_target), every cable against its rated load, and no cable slack that the
/// reference holds taut.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "slender/control/cycle_controller.hpp"
#include "slender/control/reference.hpp"
#include "slender/control/safety.hpp"
#include "slender/sim/simulated_pack.hpp"

namespace slender::sim {

/// What one cycle saw and did, for logs and replays.
struct CycleRecord {
  const control::ControlInput& input;
  const control::ControlOutput& output;
  control::StepStatus status;
  const control::SlowStepResult* slow;  ///< this cycle's slow step, or null
};

struct LockstepOptions {
  /// A cable under this share of its pretension is slack [-].
  double slack_share = 0.2;
  /// A cable the reference holds at or above this share of its pretension is held taut [-].
  double taut_share = 0.95;
  /// Stop after this many solves in a row that found no equilibrium.
  int max_failed_solves = 20;
  /// Progress: (cycle, cycles), every progress_every cycles.
  std::function<void(std::int64_t, std::int64_t)> progress;
  std::int64_t progress_every = 10000;
  /// Called after every update() (before the pack steps).
  std::function<void(const CycleRecord&)> on_cycle;
  /// The safety supervisor (docs/safety.md), or null: it checks every cycle's readings and the
  /// controller's commands before they go out; once it trips, the run holds for hold_after_trip
  /// [s] and stops (LockstepStatus::Tripped). reset() by the run.
  control::SafetySupervisor* safety = nullptr;
  double hold_after_trip = 0.5;
  /// The e-stop asked for at this simulated time [s] (< 0: never); needs `safety`.
  double estop_time = -1.0;
};

/// The worst over one stretch of the mission.
struct StretchFigures {
  std::string name;
  std::int64_t first_cycle = 0, last_cycle = 0;
  double worst_tool_error = 0.0;  ///< judged cycles only [m]
  std::int64_t worst_cycle = 0;
  double worst_feed = 0.0;        ///< [m]
  double peak_tension = 0.0;      ///< [N]
  int judged_solves = 0;
};

/// One sample of the truth at a solve of the arm.
struct TruthSample {
  std::int64_t cycle = 0;
  double time = 0.0, feed = 0.0;  ///< [s], [m]
  double tool_error = 0.0;        ///< the true tool against the reference's [m]
  double marker_error = 0.0;      ///< the controller's view [m]
  double peak_tension = 0.0, least_taut_tension = 0.0;  ///< [N]
  bool judged = false;
};

enum class LockstepStatus { Complete, NoEquilibrium, Tripped };
const char* to_string(LockstepStatus status);

struct LockstepResult {
  LockstepStatus status = LockstepStatus::Complete;
  std::string message;
  std::int64_t cycles = 0;   ///< cycles run
  double time = 0.0;         ///< simulated [s]
  std::vector<StretchFigures> stretches;  ///< in the order met
  std::vector<TruthSample> samples;       ///< one per solve
  double worst_tool_error = 0.0;          ///< judged cycles [m]
  std::int64_t worst_tool_cycle = 0;
  int over_rated_solves = 0;   ///< solves with a cable over its rated load
  std::string first_over_rated;
  int slack_solves = 0;        ///< solves with a cable slack that the reference held taut
  std::string first_slack;
  double peak_tension = 0.0;
  std::string peak_tension_cable;
  double final_tool_error = 0.0;  ///< at the last solve [m]
  control::ControlDiagnostics diagnostics;
  int solves = 0, failed_solves = 0;
  /// With a supervisor: what tripped it (TripKind::None: nothing), its account of the hold.
  bool supervised = false;
  control::Trip trip;
  std::string trip_message;  ///< "cycle 200 (0.200 s, feed 0.0 mm): over rated load: s3+ read 205.1 N, rated 130 N"
  control::SafetyDiagnostics safety;
  std::string hold_message;  ///< how the hold ended: within every limit, or the worst excess
  bool is_complete() const { return status == LockstepStatus::Complete; }
  /// Complete, the tool within `limit` at every judged solve, no cable over its rating, none slack.
  bool meets(double limit) const {
    return is_complete() && worst_tool_error <= limit && over_rated_solves == 0 && slack_solves == 0;
  }
};

/// Runs `source` on `controller` against `pack` from the pack's present state (see the header).
/// @throws InvalidArgument for a first reference the controller refuses.
LockstepResult run_lockstep(control::CycleController& controller, SimulatedPack& pack,
                            const control::ReferenceSource& source, const LockstepOptions& options = {});

/// Fills `input` from the pack's sensors (encoders, load cells, markers) and its time.
void read_sensors(const SimulatedPack& pack, control::ControlInput& input);

}  // namespace slender::sim
