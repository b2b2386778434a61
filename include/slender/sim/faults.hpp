#pragma once
/// Faults the simulated pack can be told to suffer, to rehearse the safety supervisor's reactions
/// (docs/safety.md has each kind's expected reaction and the measured fault matrix).
///
/// On the command line a fault reads `KIND@TIME_S[:key=value,...]`, e.g. `load-cell-spike@0.2:cable=s3+,size_n=200`.
/// Keys: `cable` (a cable's name or its 1-based number; default the first), `cycles` (how long it
/// lasts, 0: to the end), `size_n` (a load cell's spike or bias [N]), `slack_mm` (how far a slack
/// cable has gone loose [mm]).
#include <cstdint>
#include <string>
#include <vector>

#include "slender/model/robot_model.hpp"

namespace slender::sim {

enum class FaultKind : std::uint8_t {
  EncoderDropout,  ///< the unit's encoder reads 0 (a lost count, a reset)
  LoadCellSpike,   ///< the unit's load cell reads size_n more (by default for 1 cycle)
  LoadCellBias,    ///< the unit's load cell reads size_n more, to the end
  StuckMotor,      ///< the unit's spool stops and stays where it is, whatever it is commanded
  CableSlack,      ///< the cable goes slack_mm loose at the arm (a slipped anchor)
  CableBreak,      ///< the cable breaks: the arm loses it, its load cell reads 0
  MarkerLost,      ///< the tracker gives no fix (by default for 100 cycles)
  StaleReadings,   ///< every unit's reading stops advancing (by default for 10 cycles): lost on the bus
};
const char* to_string(FaultKind kind);

struct Fault {
  FaultKind kind = FaultKind::EncoderDropout;
  double time = 0.0;   ///< when it strikes [s]
  int unit = 0;        ///< the cable (unit) it strikes, 0-based
  std::int64_t cycles = 0;  ///< how many pack steps it lasts; 0: to the end
  double size = 0.0;   ///< LoadCellSpike/Bias: [N]; CableSlack/Break: how far the cable went loose [m]
};

/// Parses `KIND@TIME_S[:key=value,...]` (see the header).
/// @throws InvalidArgument naming `flag` and what is wrong.
Fault parse_fault(const std::string& text, const model::RobotModel& model, const std::string& flag = "--fault");

/// "load-cell-spike@0.2 s on s3+ (200 N, 1 cycle)".
std::string describe(const Fault& fault, const model::RobotModel& model);

}  // namespace slender::sim
