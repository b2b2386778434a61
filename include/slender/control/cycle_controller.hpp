#pragma once
/// The arm's controller one cycle at a time (as ruckig's update(input, output)): reset() once,
/// then update() every period with the reference, the 29 encoders and load cells and the marker
/// sample, giving every motor unit its command. update() neither allocates nor throws.
///
/// Two rates (docs/control.md, "The cycle"):
/// - fast, every cycle: a position loop per motor on its encoder, v = v_ref + k_p·(u_ref + δu − u_enc)
///   (the feedback off within a dead band of two encoder counts),
///   toward the reference's displacement u_ref (the plan's statics feedforward) moved by the slow
///   loop's correction δu; with spare_margin set, a spare cable (the one of its section the plan
///   holds at its pretension) is commanded on its load cell instead, v = (T_ref − T_cell)/(τ_T·EA/L);
/// - slow, every slow_every cycles: the shape correction of ShapeController (damped least squares on
///   the marker errors, at the commanded shape), made into cable displacements
///   δu = ΔL(x_ref) − ΔL(x_ref + c) (paper eq. 3–5), plus the tension floor's common pulls on the
///   load cells (ShapeController::guard_tensions). The runner calls slow_step() at the cycles where
///   is_slow_cycle() says so; its δu starts at the cycle slow_latency_cycles later and is blended in
///   over ramp_cycles (smoothstep), so that a run is a function of its inputs alone.
#include <cstdint>
#include <memory>
#include <vector>

#include "slender/control/motor_unit.hpp"
#include "slender/control/shape_controller.hpp"
#include "slender/model/robot_model.hpp"
#include "slender/statics/statics_types.hpp"

namespace slender::statics {
class Workspace;
}

namespace slender::control {

/// How the slow loop makes its correction of the configuration numbers into motor displacements.
enum class CorrectionMap {
  /// δu = u_inv(x_ref + c) − u_inv(x_ref): the inverse statics of the corrected and of the
  /// reference configuration under the controller's load (payload_mass, no walls), each solve
  /// warm-started from its last. The loaded arm then reaches the corrected section sums with
  /// every cable at or above its pretension (the inverse's least tension set), so a correction
  /// that lifts a sagging tool pulls its driving cables harder instead of paying the others out
  /// until they go slack (docs/control.md, "The correction through the statics").
  Statics,
  /// δu = ΔL(x_ref) − ΔL(x_ref + c) + the tension floor's common pulls (paper eq. 3–5): the even
  /// split's cable-length change, blind to the arm's compliance. Cheap (no solve).
  Kinematic,
};
const char* to_string(CorrectionMap map);

struct CycleControllerOptions {
  double period = 1e-3;        ///< the fast loop's period [s]; at least kMinimumPeriod
  int slow_every = 50;         ///< cycles per slow-loop update (the shape correction)
  int slow_latency_cycles = 1; ///< a slow update computed at cycle k starts at cycle k + this
  int ramp_cycles = 25;        ///< a slow update's change is blended in over this many cycles
  double position_gain = 200.0;          ///< k_p: a motor's position error decays as e^(−k_p·t) [1/s]
  double tension_time_constant = 0.02;   ///< τ_T: a spare cable's tension error decays as e^(−t/τ_T) [s]
  double max_speed = 0.02;               ///< the largest cable speed commanded [m/s]
  /// No position feedback while a motor is this close to its target [m]: two encoder counts.
  /// Without it the loop dithers a motor by a count, and every turn of a motor is a friction
  /// reversal for its cable (the arm jumped by millimetres, docs/control.md).
  double position_deadband = 2e-6;
  /// No tension feedback while a load cell is this close to its setpoint [N]: twice its noise.
  double tension_deadband = 0.1;
  /// A cable whose reference tension is within this share above its pretension may be its
  /// section's spare (the lowest of its section), held on tension (1.02, say); 0: every cable on
  /// position, the default: with the spares on tension the C-c hold wanders 1–3 mm instead of
  /// settling at 0.35 mm (docs/control.md, "Spare cables").
  double spare_margin = 0.0;
  /// A cable whose load cell reads below this share of its pretension is pulled in on its load
  /// cell, whatever its position loop asks (as a cable over its rating is paid out): no cable
  /// goes slack and lets its section fold (docs/control.md). 0: off. Above the 20 % a lock-step
  /// run calls slack; at half the pretension it fought the shape correction, which lifts a
  /// sagging tool partly by paying the spares out below their pretension (the C-c hold stayed at
  /// 0.51 mm against 0.35 mm).
  double load_cell_floor = 0.3;
  /// The slow loop's step control: a correction after which the marker error grew by more than
  /// this share (and beyond twice the dead band) is taken back by half, and the next steps are
  /// shortened (halved per failure, doubled per success up to the full step): where the arm
  /// answers a correction the other way than the model's Jacobian says (a cable gone slack, a
  /// joint on its interlock), the loop backs off instead of winding the error up. 0: off.
  double backoff_growth = 0.2;
  /// The slow loop's correction: gain, damping, posture gain, markers, sections, largest step;
  /// its tolerance is a dead band (no correction while every marker is within it).
  ControllerOptions shape;
  CorrectionMap correction_map = CorrectionMap::Kinematic;
  /// The payload the controller's statics assumes at the tool [kg] (CorrectionMap::Statics).
  double payload_mass = 0.0;
  /// The controller's statics solves: 1e-8 N·m (a joint to about 1e-7 rad), no stability check.
  statics::Options statics = default_statics();
  static statics::Options default_statics();
  /// @throws InvalidArgument.
  void validate() const;
};

/// The shortest period accepted [s]: below it one update (about 5 µs here) and a bus cycle to 29
/// units would not fit.
inline constexpr double kMinimumPeriod = 50e-6;

/// What the controller follows: a plan's step (interpolated by the caller) or a hold.
struct ControlReference {
  VectorX numbers;        ///< x_ref: configuration numbers [rad] (kinematics::configuration_numbers)
  VectorX displacements;  ///< u_ref: the statics' feedforward motor displacements [m], + pulling in
  VectorX tensions;       ///< the statics' cable tensions there [N] (a spare cable's setpoint)
  std::vector<bool> movable;  ///< per section: whether the slow loop may change its correction
  double feed = 0.0;      ///< the feed [m] (logged; not used by the loop)
  /// The markers' goals in the model's frame [m], one per marker (sized by make_input), when
  /// has_targets: a plan's loaded arm, say (the statics' joint split under the plan's payload).
  /// Without: where x_ref's even split puts the markers (the shape itself).
  std::vector<Vector3> targets;
  bool has_targets = false;
};

/// One cycle's input. Make it with CycleController::make_input() (sized once), then only assign.
struct ControlInput {
  ControlReference reference;
  VectorX encoders;    ///< per motor unit [m]
  VectorX load_cells;  ///< per motor unit [N]
  MarkerReading markers;
  double time = 0.0;   ///< [s]
};

/// One cycle's output. Make it with CycleController::make_output().
struct ControlOutput {
  std::vector<MotorCommand> commands;  ///< per motor unit
  std::int64_t cycle = 0;
  double marker_error = 0.0;  ///< the largest marker error of the last fix against the slow loop's targets [m]
  bool slow_started = false;  ///< a slow update started this cycle
};

/// How one cycle went (the worst thing that happened in it; counters in Diagnostics).
enum class StepStatus : std::uint8_t {
  Working,          ///< every command within its limits
  SpeedLimited,     ///< a command's speed was cut to max_speed
  BelowFloor,       ///< a load cell read below its floor: that unit pulls in
  OverRatedLoad,    ///< a load cell read above its cable's rated load: that unit pays out
  InvalidInput,     ///< the input does not fit or is not finite: every unit commanded to stand still
};
const char* to_string(StepStatus status);

struct ControlDiagnostics {
  std::int64_t cycles = 0;
  std::int64_t speed_limited_cycles = 0;
  std::int64_t over_rated_cycles = 0;
  std::int64_t below_floor_cycles = 0;
  std::int64_t invalid_inputs = 0;
  std::int64_t slow_steps = 0;
  std::int64_t slow_steps_corrected = 0;  ///< slow steps outside the dead band (a correction made)
  std::int64_t stale_markers = 0;         ///< slow steps without a valid fix
  std::int64_t statics_failures = 0;      ///< slow steps whose statics did not converge
  std::int64_t backoffs = 0;              ///< slow steps that took back half of the last correction
};

/// What one slow step did.
struct SlowStepResult {
  bool corrected = false;   ///< outside the dead band: a new correction was made
  bool saturated = false;   ///< the interlock box cut the correction
  bool tension_guarded = false;  ///< the tension floor pulled a section's cables in
  /// CorrectionMap::Statics: a solve did not converge (or the corrected shape is beyond an
  /// interlock), so the last displacements of the correction were kept.
  bool statics_failed = false;
  bool backed_off = false;  ///< the last correction made the error worse: half of it taken back
  double error = 0.0;       ///< the largest marker error it saw [m]
  int error_marker = 0;
  std::int64_t starts_at = 0;  ///< the cycle its δu starts
};

class CycleController {
 public:
  /// @throws InvalidArgument for bad options or markers/sections that are not the robot's.
  CycleController(const model::RobotModel& model, CycleControllerOptions options = {});
  ~CycleController();
  CycleController(CycleController&&) noexcept;
  CycleController& operator=(CycleController&&) = delete;

  ControlInput make_input() const;
  ControlOutput make_output() const;

  /// Starts a run at cycle 0 with no correction; `first` is the first cycle's input (the arm at
  /// rest): the references' rates start from it. @throws InvalidArgument when it does not fit.
  void reset(const ControlInput& first);

  /// One fast cycle (see the header). No allocation, no throw.
  StepStatus update(const ControlInput& input, ControlOutput& output);

  /// Whether the runner should call slow_step() before update() at cycle `cycle`.
  bool is_slow_cycle(std::int64_t cycle) const { return cycle % options_.slow_every == 0; }
  /// The slow loop's update from this cycle's input (see the header): allocates, so call it where
  /// a slow period's time is allowed (in a real set-up, another thread that hands δu over).
  SlowStepResult slow_step(const ControlInput& input);

  /// The next cycle update() will run.
  std::int64_t cycle() const { return cycle_; }
  /// The slow loop's accumulated correction per configuration number [rad].
  const VectorX& correction() const { return correction_; }
  /// The correction's displacements being blended toward [m].
  const VectorX& correction_displacements() const { return delta_to_; }
  const std::vector<Vector3>& targets() const { return targets_; }
  const ControlDiagnostics& diagnostics() const { return diagnostics_; }
  const CycleControllerOptions& options() const { return options_; }
  const ShapeController& shape() const { return shape_; }

 private:
  const model::RobotModel& model_;
  CycleControllerOptions options_;
  ShapeController shape_;  ///< the slow loop's math (marker Jacobian, damped least squares, tension floor)
  std::vector<std::vector<int>> section_cables_;  ///< per section: its cables
  VectorX stiffness_;        ///< per cable: EA/L, straight, inside and outside the arm [N/m]
  VectorX correction_;       ///< per number [rad]
  VectorX delta_from_, delta_to_, pending_delta_;  ///< per cable [m]
  VectorX last_target_;      ///< per cable: last cycle's position target [m]
  std::vector<Vector3> targets_;  ///< the markers' targets at the last slow step [m]
  std::vector<bool> spare_;  ///< per cable: on tension this cycle
  std::int64_t cycle_ = 0;
  std::int64_t ramp_start_ = 0;
  std::int64_t pending_start_ = -1;  ///< the cycle pending_delta_ starts; −1 none
  bool has_targets_ = false;
  ControlDiagnostics diagnostics_;
  // CorrectionMap::Statics: the controller's load, and each solve's last answer (its warm start).
  statics::Load statics_load_;
  statics::StaticsResult warm_reference_, warm_corrected_;
  bool has_warm_ = false;
  std::unique_ptr<statics::Workspace> workspace_;
  // The step control (backoff_growth): the last correction's step per number, the error before it.
  VectorX last_step_;
  double error_before_step_ = 0.0;
  double trust_ = 1.0;  ///< the share of the full step the next correction may take
  /// The statics' δu for the corrected numbers x against x_ref; false when a solve failed.
  bool statics_correction(const VectorX& x_ref, const VectorX& x, VectorX& delta);
  bool fits(const ControlInput& input) const;
  /// The markers' targets of a reference: its own, or its numbers' even split.
  void set_targets(const ControlReference& reference);
};

}  // namespace slender::control
