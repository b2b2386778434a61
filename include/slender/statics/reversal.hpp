#pragma once
/// What reversing a cable's friction does to the loaded arm at one configuration.
///
/// The inverse statics holds the 16 section sums, but how a section's angle splits over its
/// joints depends on the friction along every cable, and so on which way each cable last slid
/// (model-notes §3). friction_reversals() solves the inverse once with the given directions, then
/// once per cable with that cable alone reversed (pulling ↔ releasing; a frictionless cable has
/// nothing to reverse), and once with every cable reversed, each warm-started from the first,
/// and reports how far the tool and the disks move and how the cable's input tension changes.
/// It measures the spread an open-loop plan cannot control (docs/planning.md: on the default
/// insertion a single tip cable moves the tool by up to 11 mm).
#include <string>
#include <vector>

#include "slender/kinematics/configuration.hpp"
#include "slender/model/robot_model.hpp"
#include "slender/statics/statics_types.hpp"

namespace slender::statics {

/// Pulling ↔ Releasing (None stays None).
FrictionDirection reversed(FrictionDirection direction);

/// The motor travel a cable's reversal takes before the cable slides the other way (its stick
/// phase, the backlash of a tendon in its holes). While the motor turns back, static friction
/// holds the cable in the holes; it slides again once its tension profile has turned from the old
/// direction's to the new one's with the same tension at the anchor, and the motor has by then
/// taken up the difference in stretch: w = T·c_old − T'·c_new, T' = T·F_old/F_new (F the
/// cumulative friction factor to the anchor, c the stretch compliance,
/// generalized_forces.hpp), at joint angles q and input tension T [m]. Zero for a frictionless
/// cable.
/// @throws InvalidArgument for a cable index or sizes that do not fit the model.
double reversal_travel(const model::RobotModel& model, const VectorX& q, const VectorX& tensions, int cable,
                       FrictionDirection from);

/// One cable's turn on the held arm, with friction that can stick (stick_slip.hpp): from the base
/// solve's sliding state, every motor fixed but this cable's, turned back by kHeldTurnFactor × its
/// reversal_travel (past the whole-cable model's stick phase); how far the tool moves and how many
/// of the cable's holes slip back.
struct HeldTurn {
  bool computed = false;
  Status status = Status::Converged;
  double travel = 0.0;             ///< how far the motor turned back [m]
  double tool_displacement = 0.0;  ///< |Δp| of the tool frame's origin [m]
  int holes = 0;                   ///< the cable's holes
  int holes_reversed = 0;          ///< of them, slipping the other way from the base's sliding
  bool is_converged() const { return status == Status::Converged || status == Status::RatedLoadExceeded; }
};
inline constexpr double kHeldTurnFactor = 1.05;

/// The effect of one reversal against the base solve.
struct Reversal {
  int cable = -1;  ///< the cable reversed; −1: every cable
  Status status = Status::Converged;
  std::string message;          ///< the solver's, when it did not converge
  double tension_before = 0.0;  ///< the cable's input tension in the base solve [N] (cable ≥ 0)
  double tension_after = 0.0;   ///< ... reversed [N]
  double tool_displacement = 0.0;  ///< |Δp| of the tool frame's origin [m]
  double tool_rotation = 0.0;      ///< angle between the tool frames [rad]
  double largest_disk_displacement = 0.0;  ///< [m]
  int largest_disk = 0;                    ///< where (disk index, 0 the base)
  HeldTurn held;                           ///< (friction_reversals with `held`) the held arm's turn
  bool is_converged() const { return status == Status::Converged || status == Status::RatedLoadExceeded; }
};

struct ReversalReport {
  StaticsResult base;               ///< the inverse with the given directions
  std::vector<Reversal> cables;     ///< one per cable with friction to reverse, in cable order
  Reversal all;                     ///< every cable reversed
  /// The reversal among `cables` that moves the tool most (−1 when none converged).
  int largest() const;
};

/// @param held also each cable's HeldTurn (a hold solve per cable: about 0.4 s each at C-c).
/// @throws InvalidArgument for a bad configuration, load or directions (as solve_inverse).
ReversalReport friction_reversals(const model::RobotModel& model, const kinematics::SectionConfiguration& configuration,
                                  const Load& load, const std::vector<FrictionDirection>& directions,
                                  const Options& options = {}, bool held = false);

}  // namespace slender::statics
