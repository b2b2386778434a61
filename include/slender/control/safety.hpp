#pragma once
/// The safety supervisor: sits between the controller's output and the motor units and checks, every
/// cycle and before any command goes out, the readings (the watchdog) and the commands (the envelope).
/// On the first thing wrong it latches a safe hold and records why (docs/safety.md). check() neither
/// allocates nor throws, as CycleController::update().
///
/// - Watchdog: every unit's MotorReading::sequence must advance each cycle; a reading that has not
///   for more than `stale_cycles` cycles is stale, one whose sequence went back is out of sequence;
///   a marker fix older than `marker_stale_cycles` is lost. A non-finite reading trips at once.
/// - Readings against the limits: a load cell above its cable's rated load or below its floor (a
///   cable slack or broken), an encoder that jumped farther than its motor can move in a cycle (a
///   dropout), an encoder that does not follow the commanded speeds (a stuck motor).
/// - Envelope, on the commands: a speed above the motor's, a pull that the cable's stiffness says
///   would take its load cell past its rating within the cycle. A command's acceleration above the
///   motor's is slewed to it, and a pay-out that would take its cable below its floor is cut to
///   stop at the floor; both are counted (SafetyDiagnostics), no silent clamp: the controller pays
///   a cable out near its own floor in normal work, and a cable that does go under trips on its
///   reading the next cycle.
/// - The safe hold: every unit on position at its encoder, its speed brought to 0 within its
///   acceleration limit, except a cable above its rating, which pays out toward it, and a cable below
///   its floor, which pulls in toward it, each for at most `recover_travel` (past that the hold
///   cannot help it: a broken cable, a biased load cell).
///   The hold reports whether every cable is within its limits and, when not, the worst excess.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "slender/control/cycle_controller.hpp"
#include "slender/control/motor_unit.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::control {

/// One motor unit's limits, SI.
struct UnitLimits {
  double max_speed = 0.0;         ///< [m/s]
  double max_acceleration = 0.0;  ///< [m/s²]
  double tension_floor = 0.0;     ///< the least tension a working cable reads [N]
  double rated_load = 0.0;        ///< the cable's rated load [N]
  double following_error = 0.0;   ///< the largest drift of the encoder from the integrated commands [m]
};

/// Per motor unit, indexed like the model's cables.
struct MotorLimits {
  std::vector<UnitLimits> units;
  /// The defaults: every rated load from the robot file, the floor at `floor_share` of each
  /// cable's pretension, every motor at the simulated drive's speed and acceleration.
  static MotorLimits from_model(const model::RobotModel& model, double max_speed = 0.03, double max_acceleration = 2.0,
                                double floor_share = 0.2, double following_error = 0.5e-3);
  /// @throws InvalidArgument naming the unit and the limit (a negative or inverted one).
  void validate(const model::RobotModel& model) const;
};

/// Why the supervisor tripped.
enum class TripKind : std::uint8_t {
  None,
  EStop,            ///< asked for (estop())
  StaleReading,     ///< a unit's reading did not advance for more than stale_cycles
  OutOfSequence,    ///< a unit's reading's sequence went back
  InvalidReading,   ///< a reading not finite
  MarkerLost,       ///< no valid marker fix for more than marker_stale_cycles
  EncoderJump,      ///< an encoder moved farther in a cycle than its motor can
  NotFollowing,     ///< an encoder drifted from the integrated commands (a stuck motor)
  OverRatedLoad,    ///< a load cell read above its cable's rated load
  BelowFloor,       ///< a load cell read below its cable's floor (slack or broken)
  CommandOverSpeed, ///< the envelope: a command above its motor's speed
  CommandOverRated, ///< the envelope: a pull that would take the cable past its rating this cycle
};
const char* to_string(TripKind kind);

/// What tripped the supervisor, where and when.
struct Trip {
  TripKind kind = TripKind::None;
  std::int64_t cycle = -1;
  double time = 0.0;  ///< [s]
  int unit = -1;      ///< the unit (cable) concerned, −1 for none
  double value = 0.0, limit = 0.0;  ///< what was seen and its limit (SI; cycles for the watchdog)
};

/// "over rated load: s3+ read 205.1 N, rated 130 N" (allocates: not for the cycle).
std::string describe(const Trip& trip, const model::RobotModel& model);

enum class SafetyState : std::uint8_t {
  Running,  ///< every check passed; the controller's commands went out (slewed at most)
  Holding,  ///< latched in the safe hold
};
const char* to_string(SafetyState state);

struct SafetyOptions {
  int stale_cycles = 3;            ///< a reading older than this many cycles trips
  /// A load cell under its floor for more than this many readings in a row trips (a cable slack
  /// or broken); 0: the first one.
  int floor_cycles = 50;
  int marker_stale_cycles = 200;   ///< a marker fix older than this many cycles trips (0: not watched)
  double period = 1e-3;            ///< the cycle [s]
  double hold_pay_out_time = 0.02; ///< in the hold, a cable above its rating pays out by (T − rated)/(this·EA/L) [s]
  double recover_travel = 0.5e-3;   ///< in the hold, a cable outside its limits is moved at most this far toward them [m]
  /// @throws InvalidArgument.
  void validate() const;
};

struct SafetyDiagnostics {
  std::int64_t cycles = 0;
  std::int64_t slewed_cycles = 0;  ///< cycles with a command's acceleration slewed to its motor's
  std::int64_t floor_cut_cycles = 0;  ///< cycles with a pay-out cut to stop its cable at its floor
  std::int64_t hold_cycles = 0;
  bool hold_within_limits = true;  ///< at the last hold cycle every load cell between floor and rating
  int worst_unit = -1;             ///< the hold's worst excess: its unit, −1 for none
  double worst_excess = 0.0;       ///< [N]: above the rating (+) or below the floor (−)
  bool recover_exhausted = false;  ///< a cable outside its limits was moved recover_travel and still is
};

/// How the hold ended: "the hold is within every limit", or its worst excess named.
std::string describe_hold(const SafetyDiagnostics& diagnostics, const MotorLimits& limits, const model::RobotModel& model);

class SafetySupervisor {
 public:
  /// @throws InvalidArgument for limits that are not one per cable or bad options.
  SafetySupervisor(const model::RobotModel& model, MotorLimits limits, SafetyOptions options = {});

  /// Starts watching at cycle 0 from the first readings (the arm at rest). Allocates nothing after
  /// construction. @throws InvalidArgument when the readings are not one per unit.
  void reset(std::span<const MotorReading> readings);
  /// Asks for the e-stop: the next check() latches the hold with TripKind::EStop.
  void estop() { estop_requested_ = true; }

  /// The cycle's checks (see the header) on the readings and on `output`'s commands, which it may
  /// slew, or replace by the hold's. No allocation, no throw.
  SafetyState check(const ControlInput& input, std::span<const MotorReading> readings, ControlOutput& output);

  bool holding() const { return trip_.kind != TripKind::None; }
  const Trip& trip() const { return trip_; }
  const SafetyDiagnostics& diagnostics() const { return diagnostics_; }
  const MotorLimits& limits() const { return limits_; }
  const SafetyOptions& options() const { return options_; }

 private:
  const model::RobotModel& model_;
  MotorLimits limits_;
  SafetyOptions options_;
  VectorX stiffness_;  ///< per cable EA/L [N/m]
  std::vector<std::uint64_t> last_sequence_;
  std::vector<int> stale_;        ///< per unit: cycles since its reading last advanced
  std::vector<int> below_;        ///< per unit: readings in a row under its floor
  VectorX last_encoder_;   ///< per unit: its last new reading [m]
  VectorX last_velocity_;  ///< per unit: last cycle's command [m/s]
  VectorX expected_;       ///< per unit: the encoder at reset plus the integral of the commands since [m]
  VectorX recovered_;      ///< per unit: how far the hold has moved it toward its limits [m]
  std::uint64_t marker_sequence_ = 0;
  int marker_stale_ = 0;
  std::int64_t cycle_ = 0;
  bool estop_requested_ = false;
  Trip trip_;
  SafetyDiagnostics diagnostics_;
  void latch(TripKind kind, double time, int unit, double value, double limit);
  /// Looks for a trip in the readings; false when they pass.
  bool check_readings(const ControlInput& input, std::span<const MotorReading> readings);
  bool check_envelope(const ControlInput& input, std::span<const MotorReading> readings, ControlOutput& output);
  void hold(std::span<const MotorReading> readings, ControlOutput& output);
  /// v toward `wanted` within the unit's acceleration limit from last cycle's command.
  double slew(int k, double wanted) const;
};

}  // namespace slender::control
