#pragma once
/// The boundary between the controller and the arm's hardware: the 29 motor units (paper Sec. II:
/// each a motor on a spool, a linear encoder and a load cell) and the sensor that tracks markers on
/// the arm (a tracked tool, or a shape sensor's section ends). A real set-up implements these over
/// its bus; sim::SimulatedPack implements them on the statics' arm. Nothing here allocates or throws.
#include <cstdint>
#include <vector>

#include "slender/core/types.hpp"

namespace slender::control {

/// What a motor unit is asked to hold.
enum class CommandMode : std::uint8_t {
  Position,  ///< its cable displacement: `position` [m], + pulling in
  Tension,   ///< its load cell's tension: `tension` [N] (a spare cable kept taut)
};
const char* to_string(CommandMode mode);

/// One cycle's command to one motor unit. The controller closes the loop on the unit's own encoder
/// (position) or load cell (tension) and sends the velocity it wants; the unit's drive runs its
/// velocity loop and enforces the limits. The setpoints ride along for the drive's own watchdog.
struct MotorCommand {
  CommandMode mode = CommandMode::Position;
  double position = 0.0;   ///< (Position) the displacement to hold [m]
  double tension = 0.0;    ///< (Tension) the tension to hold [N]
  double velocity = 0.0;   ///< the spool's commanded cable speed [m/s], + pulling in
  double max_speed = 0.0;  ///< the drive must not exceed this cable speed [m/s]
  double max_tension = 0.0;  ///< the drive stops pulling in above this load-cell tension (the cable's rated load) [N]
};

/// One sample of one motor unit's sensors.
struct MotorReading {
  double encoder = 0.0;    ///< cable displacement [m], + pulling in (quantised)
  double load_cell = 0.0;  ///< cable tension [N] (with the cell's noise and offset)
  std::uint64_t sequence = 0;  ///< counts the samples: a repeated number is a stale reading
  double time = 0.0;       ///< when it was taken [s]
};

enum class MotorStatus : std::uint8_t {
  Disabled,   ///< not driving: holds its brake
  Enabled,    ///< following its commands
  Saturated,  ///< following, with its speed or acceleration at a limit this cycle
  Fault,      ///< stopped itself (over its rated load, say): needs enable() again
};
const char* to_string(MotorStatus status);

/// One motor unit: a spool, its encoder and its load cell.
class MotorUnit {
 public:
  virtual ~MotorUnit() = default;
  /// The command for the coming cycle (kept until the next one).
  virtual void command(const MotorCommand& command) = 0;
  /// The latest sample of the encoder and the load cell.
  virtual MotorReading read() const = 0;
  virtual MotorStatus status() const = 0;
  /// Enables (true) or disables (false, brake on) the drive; enable also clears a fault.
  virtual void enable(bool on) = 0;
};

/// The arm's motor units, indexed like the model's cables.
class MotorPack {
 public:
  virtual ~MotorPack() = default;
  virtual int size() const = 0;
  virtual MotorUnit& unit(int k) = 0;
  virtual const MotorUnit& unit(int k) const = 0;
};

/// One sample of the tracked markers, in the arm's base frame B (the feed carriage's frame) [m].
struct MarkerReading {
  std::vector<Vector3> p_BM;    ///< per marker; sized once by the sensor
  bool valid = false;           ///< false: no fix this sample (occlusion, sensor not ready)
  std::uint64_t sequence = 0;   ///< counts the fixes: a repeated number is a stale sample
  double time = 0.0;            ///< [s]
};

/// A tracker of points on the arm (control::Marker: a point on a disk's axis).
class MarkerSensor {
 public:
  virtual ~MarkerSensor() = default;
  virtual int marker_count() const = 0;
  /// Copies the latest sample into `reading` (sized marker_count(); no allocation once it is).
  virtual void read(MarkerReading& reading) const = 0;
};

}  // namespace slender::control
