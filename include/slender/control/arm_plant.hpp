#pragma once
/// The arm under displacement control, with its friction history: the plant a controller drives
/// in simulation.
///
/// The robot's 29 motor units set cable displacements (paper Sec. II: each with a linear encoder and
/// a load cell). Given the displacements, the arm settles where the forward displacement statics
/// puts it (statics::solve_forward_displacement: cables as springs, friction, gravity, payload, any
/// channel walls of the load). What friction does depends on which way each cable last slid
/// (model-notes §3), so the plant keeps every cable's state:
/// - sliding one way: its motor moving on that way (or back by less than
///   PlantOptions::reversal_threshold from the furthest it went, so that a slow creep back is a
///   turn too) moves the cable with it;
/// - stuck: its motor has turned back. Static friction holds the cable in its holes until the motor
///   has taken up the difference in stretch between the two directions' tension profiles
///   (statics::reversal_travel, 0.01–0.25 mm on the default robot); meanwhile the arm sees the
///   cable as it was at the turn (the backlash of a tendon in a sheath). Past that travel the cable
///   slides the other way; a motor that returns to the turn point first slides on as before.
/// An instant reversal at the turn (the planner's reading of model-notes §3) would make the arm
/// jump by up to millimetres when a motor turns back by a micron; the stick phase is what keeps a
/// control loop's small corrections from doing that. While a cable is stuck the plant still lets
/// it slide with its old friction as other cables move the arm (an approximation: a stuck cable
/// would hold its pieces' lengths too). Each move is solved from the last equilibrium; one that
/// does not converge is tried again from the last joint angles alone and with short Newton steps
/// (the kink of a wall contact's onset stalls a full step), then made in halves of the motors'
/// move and of the load's (a channel's entry moves with the feed).
///
/// With PlantOptions::stick_slip (issue 14) the plant has no whole-cable flips and no stick phase:
/// every move is an increment of a hold (statics::solve_hold), each hole sticking until its
/// friction reaches μ(ψ)·F_N and then slipping, from the friction state the last move left
/// (the start's sliding state at first). reversals() then counts friction events: a hole that
/// slips the other way from the way it last slipped. A move whose hold ends past the rated loads
/// from an arm within them is made in halves (the hold's fallbacks can land on a jammed
/// equilibrium).
#include <string>
#include <vector>

#include "slender/model/robot_model.hpp"
#include "slender/statics/solvers.hpp"
#include "slender/statics/statics_types.hpp"

namespace slender::control {

struct PlantOptions {
  /// A motor move smaller than this keeps its cable's friction direction [m].
  double reversal_threshold = 1e-6;
  /// A move whose equilibrium is not reached from the last one is split in halves, this deep.
  int max_bisections = 4;
  /// Per-hole stick–slip (statics::solve_hold) instead of whole-cable friction flips.
  bool stick_slip = false;
  /// Defaults: stability not checked (a plant is solved at every control cycle); an equilibrium
  /// to 1e-5 N·m (a tip joint's backbone turns 0.1 mrad under it, its disks move by microns),
  /// where the solver's own default chases round-off where disks come onto a wall or an interlock.
  statics::Options statics;
  PlantOptions() {
    statics.stability = statics::StabilityCheck::None;
    statics.residual_tolerance = 1e-5;
  }
  /// @throws InvalidArgument.
  void validate() const;
};

/// How a move of the motors ended.
enum class MoveStatus {
  Settled,        ///< the arm is at its equilibrium under the new displacements
  NoEquilibrium,  ///< none reached, not even in halves of the move: the state is unchanged
};

class ArmPlant {
 public:
  /// @param start an equilibrium of the arm (e.g. the inverse statics of the first command): its joint
  ///        angles, tensions and displacements are the plant's state.
  /// @param directions each cable's friction direction in that state.
  /// @throws InvalidArgument for a start that is not converged or does not fit the model.
  ArmPlant(const model::RobotModel& model, statics::StaticsResult start,
           std::vector<statics::FrictionDirection> directions, PlantOptions options = {});

  /// Drives the motors to `displacements` [m] (+ pulling in) under `load` and lets the arm settle.
  /// NoEquilibrium, with the state unchanged and message() saying why, when no equilibrium is reached.
  [[nodiscard]] MoveStatus move_to(const VectorX& displacements, const statics::Load& load);

  /// The arm's equilibrium; its `displacements` are what the arm sees of each cable (the motor's,
  /// or the turn point while the cable is stuck).
  const statics::StaticsResult& state() const { return state_; }
  /// The motors' displacements [m], + pulling in.
  const VectorX& motors() const { return motors_; }
  /// Cables stuck in a turn now.
  int stuck_cables() const;
  const std::vector<statics::FrictionDirection>& directions() const { return directions_; }
  /// Friction reversals since the start (a cable that slides the other way after a turn counts once;
  /// with stick_slip, a hole that slips the other way from its last slip).
  int reversals() const { return reversals_; }
  /// Forward solves since the start, bisections included.
  int solves() const { return solves_; }
  const std::string& message() const { return message_; }
  const model::RobotModel& model() const { return model_; }

 private:
  const model::RobotModel& model_;
  statics::StaticsResult state_;
  VectorX motors_;
  /// Per cable: its friction direction (the old one while stuck), whether it is stuck, and where
  /// its motor turned and how far it must travel back before the cable slides [m].
  struct CableState {
    bool stuck = false;
    double extreme = 0.0;     ///< (sliding) the motor's furthest position the way the cable slides [m]
    double turn_point = 0.0;  ///< (stuck) where the motor turned [m]
    double travel = 0.0;      ///< (stuck) how far back it must go before the cable slides [m]
  };
  std::vector<CableState> cables_;
  /// (stick_slip) per cable, per hole: the way it last slipped (+1 towards the anchor, −1, 0 never).
  std::vector<std::vector<signed char>> last_slip_;
  std::vector<statics::FrictionDirection> directions_;
  PlantOptions options_;
  statics::Workspace workspace_;
  int reversals_ = 0;
  int solves_ = 0;
  std::string message_;
  /// The equilibrium at `to` from `from`, through midpoints when a direct solve fails.
  statics::Load last_load_;  ///< the load state_ is the equilibrium under
  bool has_load_ = false;
  bool settle(const statics::StaticsResult& from, const statics::Load& from_load, const VectorX& to, const statics::Load& load,
              const std::vector<statics::FrictionDirection>& directions, int depth, statics::StaticsResult& out);
  bool settle_in_halves(const statics::StaticsResult& from, const statics::Load& from_load, const VectorX& to,
                        const statics::Load& load, const std::vector<statics::FrictionDirection>& directions, int depth,
                        statics::StaticsResult& out);
  /// (stick_slip) a move as a hold's increment.
  MoveStatus move_holding(const VectorX& displacements, const statics::Load& load);
};

}  // namespace slender::control
