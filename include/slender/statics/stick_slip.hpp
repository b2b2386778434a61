#pragma once
/// Friction that can stick: per-hole stick–slip of the cables in a hold (model-notes §7).
///
/// A cable is a chain of pieces: the length outside the arm (motor to base disk), then one piece
/// per joint it crosses, to its anchor. Its state is where its material is: each piece's unstretched
/// length M (FrictionState). Over one increment (motors moved to u, a new load) the cable slides
/// through hole i (the base disk is hole 0) by s_i, + towards the anchor, so piece g holds
/// M_g = M⁰_g + s_g − s_{g+1} (s past the anchor 0) and the outside length what the motor leaves,
/// L_rest − u − Σ_g M_g (L_rest the cable's total length, straight and unstretched). Each piece's
/// tension is T = max(0, EA·(1 − M/L(q))), L its current length: the stretch T·L/EA of the sliding
/// model, one-sided. At hole i, between the piece before it (T_in) and after it (T_out):
///
///   |T_out − T_in| ≤ μ(ψ)·|F_N|   (friction.hpp: hole_friction_limit),
///   s_i ≠ 0 only at the limit, and then T_out − T_in has the sign of s_i
///
/// (a cable paid out, s > 0, has more tension towards the anchor; one pulled in, less). Written
/// as one equation per hole, r_i − clamp(r_i + κ_i·s_i, −cap_i, cap_i) = 0 with r_i = T_out − T_in
/// and κ_i the piece's axial stiffness EA/ℓ. Per cable the holes' equations are tridiagonal in s,
/// so for given joint angles each cable's slips are solved on its own (semismooth Newton, a
/// tridiagonal solve per step), and the joint equilibrium Q(q, T(q)) = 0 is solved by the statics
/// engine with T(q) eliminated: ∂T/∂q by the implicit function theorem on each cable's stick/slip
/// set, never a dense system of all ~1,800 slips (docs/statics.md, "Friction that can stick").
///
/// A cable whose every hole slides one way is the sliding model of §3 (friction.hpp): the hold of
/// a sliding state that pulls further in gives solve_forward_displacement's answer.
#include <vector>

#include "slender/model/robot_model.hpp"
#include "slender/statics/solvers.hpp"
#include "slender/statics/statics_types.hpp"

namespace slender::statics {

/// The state of a result of the sliding model: each piece at the tension its direction's friction
/// gives (for an inverse answer, the state of an arm that reached the shape by pulling and kept its
/// sliding friction); no slips. A result that carries a friction_state gives that instead.
/// @throws InvalidArgument for a result or directions that do not fit the model.
FrictionState sliding_state(const model::RobotModel& model, const StaticsResult& result,
                            const std::vector<FrictionDirection>& directions);

/// Which law each cable follows in a hold: the stick–slip of its holes, or (stick false) sliding in
/// its direction as the sliding model has it.
struct HoldFriction {
  std::vector<bool> stick;                   ///< one per cable
  std::vector<FrictionDirection> directions; ///< one per cable; for the sliding cables
};
/// Every cable on stick–slip (the directions only say how the start slid, for sliding_state()).
HoldFriction stick_all(const model::RobotModel& model, const std::vector<FrictionDirection>& directions);

/// One increment of a hold: the motors at `displacements` [m] (+ pulling in), under `load`, from a
/// previous equilibrium `start` and the friction state its holes hold (start.friction_state, or
/// sliding_state(start, friction.directions) for a result without one). Returns the equilibrium
/// with the new friction_state; its tensions are the motor side's, its displacements the given ones.
/// The engine's fallbacks of a warm start: the pseudo-transient continuation after a stall.
/// @throws InvalidArgument for displacements, a state, friction or a start that do not fit the model.
StaticsResult solve_hold(const model::RobotModel& model, const VectorX& displacements, const Load& load,
                         const HoldFriction& friction, const StaticsResult& start, const Options& options = {},
                         Workspace* workspace = nullptr);

/// The tension of every piece of a cable in a state at joint angles q: outside the arm first, then
/// each piece from the base [N].
/// @throws InvalidArgument for a cable, q or state that do not fit the model.
VectorX piece_tensions(const model::RobotModel& model, const VectorX& q, const FrictionState& state, int cable);

/// The friction at one hole: what it holds and what it could.
struct HoleFriction {
  double force = 0.0;  ///< T_out − T_in, + where the tension rises towards the anchor [N]
  double limit = 0.0;  ///< μ(ψ)·|F_N| [N]
  double slip = 0.0;   ///< the state's slip through it [m]
};
/// Every hole of a cable, from the base disk to the last before its anchor.
std::vector<HoleFriction> hole_friction(const model::RobotModel& model, const VectorX& q, const FrictionState& state,
                                        int cable);

/// The slips through one cable's holes at fixed joint angles q (a rig that holds the arm's shape:
/// test i's cable over a hole): solved from `state` for the motor at `displacement` [m], written into
/// `next` (its entry for this cable). False when the holes' equations could not be solved.
/// @throws InvalidArgument for a cable, q or state that do not fit the model.
bool slide_cable(const model::RobotModel& model, const VectorX& q, const FrictionState& state, int cable,
                 double displacement, FrictionState& next);

/// Checks a state against the model: one entry per cable, each of its sizes.
/// @throws InvalidArgument naming the cable and what does not fit.
void check_friction_state(const model::RobotModel& model, const FrictionState& state);

}  // namespace slender::statics
