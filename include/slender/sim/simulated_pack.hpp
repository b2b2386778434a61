#pragma once
/// The 29 motor units and the marker tracker in simulation (control::MotorPack, control::MarkerSensor),
/// on the statics' arm (control::ArmPlant), stepped in lock-step simulated time with the controller.
///
/// Each drive follows its commanded cable speed through a first-order velocity loop (time constant
/// τ_v) whose acceleration and speed saturate; its encoder reads the spool's displacement quantised
/// to its resolution; its load cell reads the cable's tension with a fixed offset and white noise
/// (seeded: a run is a function of its seed). The arm settles where the forward displacement statics
/// puts it, with the plant's friction history (a cable that turns back sticks first); a statics solve
/// costs about a millisecond, so the arm is re-solved every `solve_every` steps, or sooner when a motor
/// has moved more than `solve_threshold` since the last solve. Between solves a load cell follows its
/// own cable's stretch, T = T_solve + (EA/L)·(u − u_solve).
#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <vector>

#include "slender/control/arm_plant.hpp"
#include "slender/control/motor_unit.hpp"
#include "slender/control/shape_controller.hpp"
#include "slender/model/robot_model.hpp"
#include "slender/sim/faults.hpp"

namespace slender::sim {

struct DriveOptions {
  double velocity_time_constant = 2e-3;  ///< τ_v of the drive's velocity loop [s]
  double max_speed = 0.03;               ///< the spool's largest cable speed [m/s]
  double max_acceleration = 2.0;         ///< [m/s²]
  double encoder_resolution = 1e-6;      ///< [m]
  double load_cell_noise = 0.05;         ///< standard deviation [N]
  double load_cell_offset = 0.1;         ///< each cell's offset is drawn once from ±this [N]
};

struct PackOptions {
  DriveOptions drive;
  control::PlantOptions plant;
  int solve_every = 10;            ///< re-solve the arm every this many steps
  double solve_threshold = 50e-6;  ///< ... or sooner when a motor moved this far since the last solve [m]
  double marker_noise = 0.0;       ///< the tracker's standard deviation per coordinate [m]
  std::uint64_t seed = 1;
  /// @throws InvalidArgument.
  void validate() const;
};

class SimulatedPack;

/// One simulated motor unit.
class SimulatedUnit final : public control::MotorUnit {
 public:
  void command(const control::MotorCommand& command) override { command_ = command; }
  control::MotorReading read() const override { return reading_; }
  control::MotorStatus status() const override { return status_; }
  void enable(bool on) override { status_ = on ? control::MotorStatus::Enabled : control::MotorStatus::Disabled; }
  double position() const { return position_; }  ///< the spool's true displacement [m]
  double velocity() const { return velocity_; }  ///< [m/s]

 private:
  friend class SimulatedPack;
  control::MotorCommand command_;
  control::MotorReading reading_;
  control::MotorStatus status_ = control::MotorStatus::Disabled;
  double position_ = 0.0, velocity_ = 0.0, offset_ = 0.0;
};

/// The tracker of the arm's markers, sampled at every solve of the arm.
class SimulatedMarkers final : public control::MarkerSensor {
 public:
  int marker_count() const override { return static_cast<int>(reading_.p_BM.size()); }
  void read(control::MarkerReading& reading) const override;

 private:
  friend class SimulatedPack;
  control::MarkerReading reading_;
};

/// What one step of the pack did.
enum class PackStep : std::uint8_t {
  Moved,       ///< the motors moved; the arm was not re-solved
  Solved,      ///< ... and the arm settled at its new equilibrium
  NoEquilibrium,  ///< the arm found none for the motors' positions: it stays where it was
};

class SimulatedPack final : public control::MotorPack {
 public:
  /// @param start the arm at rest (an equilibrium, its displacements the motors' positions).
  /// @param markers what the tracker sees (control::tool_markers, section_end_markers).
  /// @throws InvalidArgument for bad options or a start the plant refuses.
  SimulatedPack(const model::RobotModel& model, statics::StaticsResult start,
                std::vector<statics::FrictionDirection> directions, std::vector<control::Marker> markers,
                const statics::Load& load, PackOptions options = {});

  int size() const override { return static_cast<int>(units_.size()); }
  SimulatedUnit& unit(int k) override { return units_[k]; }
  const SimulatedUnit& unit(int k) const override { return units_[k]; }
  const SimulatedMarkers& markers() const { return markers_; }

  /// Whether the next step() re-solves the arm (so the caller knows to make its load).
  bool will_solve() const;
  /// Advances simulated time by dt [s]: every enabled drive follows its command; the arm is
  /// re-solved when will_solve() says so, under load() (called only then).
  PackStep step(double dt, const std::function<statics::Load()>& load);

  const control::ArmPlant& plant() const { return plant_; }
  double time() const { return time_; }
  std::int64_t steps() const { return steps_; }
  int solves() const { return solves_; }
  int failed_solves() const { return failed_solves_; }
  /// The true tensions now (the last solve's, followed by each cable's stretch since) [N].
  const VectorX& tensions() const { return tensions_; }
  const std::string& message() const { return plant_.message(); }
  /// The faults to suffer from now on (sim/faults.hpp), each from its time for its cycles.
  /// @throws InvalidArgument for a fault on a unit the pack does not have.
  void set_faults(std::vector<Fault> faults);
  const std::vector<Fault>& faults() const { return faults_; }

 private:
  const model::RobotModel& model_;
  PackOptions options_;
  control::ArmPlant plant_;
  std::vector<SimulatedUnit> units_;
  SimulatedMarkers markers_;
  std::vector<control::Marker> marker_points_;
  VectorX stiffness_;      ///< per cable EA/L [N/m]
  VectorX solved_motors_;  ///< the motors at the last solve [m]
  VectorX motors_;         ///< scratch: the motors now [m]
  VectorX tensions_;       ///< [N]
  std::mt19937_64 random_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double time_ = 0.0;
  std::int64_t steps_ = 0, since_solve_ = 0;
  int solves_ = 0, failed_solves_ = 0;
  std::vector<Fault> faults_;
  std::vector<std::int64_t> fault_start_;  ///< per fault: the step it struck, −1 not yet
  std::vector<char> fault_active_;         ///< per fault: whether it acts in this step
  VectorX loose_;  ///< per cable: how far it has gone loose at the arm (CableSlack, CableBreak) [m]
  void sample_markers();
  void sample_sensors();
  /// Which faults act in the step starting now.
  void update_faults();
  bool acting(FaultKind kind, int unit) const;
  /// The cable's displacement the arm sees: its spool's less how far it has gone loose [m].
  double arm_motor(int k) const { return units_[k].position_ - loose_[k]; }
};

}  // namespace slender::sim
