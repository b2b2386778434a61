#pragma once
/// Inputs and outputs shared by the static solves (model-notes §3).
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "slender/core/types.hpp"
#include "slender/kinematics/configuration.hpp"

namespace slender::statics {

/// Which way a cable slides through its holes, and so which way friction acts on it.
enum class FrictionDirection {
  Pulling,    ///< being pulled in (tightening): tension drops from the motor to the anchor
  Releasing,  ///< being paid out: tension rises from the motor to the anchor
  None,       ///< frictionless
};

const char* to_string(FrictionDirection direction);

/// Where a cable's material is along its holes: the friction state of a hold (stick_slip.hpp).
/// With the joint angles it gives every piece's tension, T = max(0, EA·(1 − M/L)) for unstretched
/// length M and current length L, and so the friction each hole holds.
struct CableFrictionState {
  /// Unstretched length of the cable outside the arm (motor to base disk), then of each piece from
  /// the base to the anchor [m].
  VectorX rest_lengths;
  /// How far the cable slid through each hole (base disk first) in the increment that led here,
  /// + towards the anchor [m]; 0 where the hole stuck.
  VectorX slips;
};
/// One entry per cable, in the robot file's order; empty: no state (a result of the sliding solves).
using FrictionState = std::vector<CableFrictionState>;

/// A straight guide the arm slides in (a borescope port). Its wall is a unilateral contact: a disk
/// centre inside the channel (0 ≤ axial position ≤ length + mouth_taper) that is more than free_radius off the
/// axis is pushed back towards it by a stiff spring, f = −k·h(ρ − free_radius)·e_ρ with
/// h(δ) = δ·exp(−δ²/2δ_s²): a penalty, linear for a disk pressing on the wall (δ ≪ δ_s: the disk
/// stays f/k beyond free_radius), largest at δ_s (0.61·k·δ_s) and fading beyond, so that a disk a
/// solver's trial step throws far out, or an arm that is not in the channel at all, is let go
/// (a shape that really needs more push ends through the wall: a collision a clearance check
/// sees); docs/statics.md.
struct Channel {
  Vector3 entry_W = Vector3::Zero();       ///< where the axis enters the channel, in W [m]
  Vector3 direction_W = Vector3::UnitZ();  ///< unit axis, pointing in
  double length = 0.0;                     ///< [m]
  double free_radius = 0.0;                ///< how far a disk centre moves off the axis before the wall pushes [m]
  double stiffness = 1e5;                  ///< the wall's penalty stiffness [N/m]
  double saturation = 0.001;               ///< δ_s: where the push is largest [m]
  /// Past the mouth the push fades out smoothly over this length (the mouth's edge carries the
  /// backbone between the last disk inside and the first outside; 0: it stops at the mouth) [m].
  double mouth_taper = 0.0;
  /// The wall's force on a disk centre at p_W (zero when clear) [N]; its derivative ∂f/∂p when asked.
  Vector3 force_on(const Vector3& p_W, Matrix3* df_dp = nullptr) const;
};

enum class WallShape {
  InsideCylinder,   ///< the disks stay inside: a port's bore, the outer liner
  OutsideCylinder,  ///< the disks stay outside: the inner liner
  Plane,            ///< the disks stay on the side the normal points to: an axial wall
  /// An edge: a circle (centre point_W, axis direction_W, radius) that the arm passes through,
  /// the mouth of a port. It holds the segment between two adjacent disks that crosses its plane,
  /// not the disks: the segment's crossing point stays within radius − the segment's radius of
  /// the axis (statics/walls.hpp).
  Ring,
};

/// A rigid wall the disks' rims may rest on: a unilateral contact of the active set (model-notes
/// §7), with gap g ≥ 0 on each rim circle of each disk it holds, a contact force λ ≥ 0 and
/// λ·g = 0 (walls.hpp). Resting on a wall is an equilibrium, reported with its force.
struct Wall {
  std::string name = "wall";               ///< named in messages and results ("port wall")
  WallShape shape = WallShape::InsideCylinder;
  Vector3 point_W = Vector3::Zero();       ///< on the axis (cylinder) or on the plane, in W [m]
  /// Unit axis (cylinder), or the plane's unit normal pointing into the free side, in W.
  Vector3 direction_W = Vector3::UnitZ();
  double radius = 0.0;                     ///< (cylinder) [m]
  /// (cylinder) The wall holds a disk some part of which lies in [axial_begin, axial_end] of the
  /// axial position (p − point)·direction [m]: its centre within its half extent along the axis of
  /// the range, and a disk across an end on its part inside (walls.hpp); a disk wholly outside it
  /// is not held (past the port's mouth).
  double axial_begin = -std::numeric_limits<double>::infinity();
  double axial_end = std::numeric_limits<double>::infinity();
  /// A hole through the wall (the port through the outer liner): a disk whose centre lies within
  /// hole_radius of the line through hole_point_W along hole_direction_W is not held (0: no hole) [m].
  Vector3 hole_point_W = Vector3::Zero();
  Vector3 hole_direction_W = Vector3::UnitZ();
  double hole_radius = 0.0;
};

/// Loads beyond the robot's own weight.
struct Load {
  double payload_mass = 0.0;                    ///< [kg] at the tool frame origin (adds to the tool's own mass)
  Vector3 tool_force_W = Vector3::Zero();       ///< external force at the tool origin, in W [N]
  Vector3 tool_moment_W = Vector3::Zero();      ///< external moment on the tool, in W [N·m]
  std::vector<Channel> channels;                ///< guides whose walls push on the disks (a penalty)
  std::vector<Wall> walls;                      ///< rigid walls on the disks' rims (unilateral contacts)
};

/// How much to say about stability.
enum class StabilityCheck {
  None,          ///< skip (fastest; control loops)
  Definiteness,  ///< Cholesky of the stiffness: stable or not
  Eigenvalue,    ///< also the smallest eigenvalue [N·m/rad]
};

/// Every number that decides how a solve converges, each with the criterion it decides
/// (docs/statics.md, "Globalisation").
struct Options {
  /// Converged: max |Q_c| over the free coordinates, every tension row and every wall contact's
  /// gap row (weighted by 1 N) at most this [N·m].
  double residual_tolerance = 1e-11;
  double constraint_tolerance = 1e-12;  ///< converged: section-sum error at most this [rad] (inverse)
  /// MaxIterations: Newton and pseudo-time steps of one solve (each continuation step counts apart).
  int max_iterations = 200;
  double max_step = 0.2;              ///< largest change of one joint coordinate per step [rad]
  /// κ of the walls' min-map: a rim is in contact while λ − κ·g > 0, so it decides which rims an
  /// iterate puts on a wall (an open rim reaching through it, g < 0) and takes off (λ < 0) [N/m].
  double wall_activation_stiffness = 1e3;
  /// Line search: the step is halved up to this many times (to 2⁻¹¹ ≈ 1/2000 of it by default)
  /// for a decrease of the merit ½|F|²; below that, Levenberg–Marquardt steps do better.
  int line_search_halvings = 11;
  /// Armijo: a step of length a is accepted when the merit falls to (1 − armijo·a) of its value.
  double armijo = 1e-4;
  /// Watchdog: full steps that change the active set (interlocks, walls, slack) and raise the merit
  /// by less than watchdog_growth are taken this many times per solve (the merit is not smooth
  /// across a change of the set).
  int watchdog_steps = 5;
  double watchdog_growth = 4.0;
  /// A free joint converged this many times a hair past its interlock is handed back to the
  /// active set before the solve says so (a loose residual tolerance lets it converge there).
  int limit_retries = 3;
  /// Levenberg–Marquardt: tries of growing damping (×10 from 1e-8 of JᵀJ's largest diagonal)
  /// when Newton's direction does not descend.
  int levenberg_marquardt_tries = 14;
  /// Stagnation: the merit fell by less than (1 − stall_ratio) over stall_window iterations. The
  /// line search then hands over to the pseudo-transient continuation.
  int stall_window = 10;
  double stall_ratio = 0.999;
  /// Pseudo-transient continuation, the last resort of every solve_* (after the warm start, the
  /// cold start and the load/shape continuation have failed; docs/statics.md): one more solve
  /// from the start whose first stall hands over to steps of Q(q) − D/Δτ·(q − q_prev) = 0 (D the magnitude of each coordinate's own stiffness,
  /// at least pseudo_time_least_damping), Δτ from pseudo_time_initial growing by the residual's
  /// fall (at most ×pseudo_time_growth per step) and shrinking by ×(1/pseudo_time_growth) on a
  /// step that raises the residual more than pseudo_time_rise. Stalled: more than
  /// pseudo_time_steps such steps without convergence. 0 steps: no pseudo-time.
  int pseudo_time_steps = 400;
  double pseudo_time_initial = 0.1;
  double pseudo_time_growth = 4.0;
  double pseudo_time_rise = 10.0;
  double pseudo_time_least_damping = 1e-3;  ///< [N·m/rad]
  /// Load and shape continuation, before the pseudo-time steps: from straight and unloaded (inverse, displacement) or from
  /// pretension (tension) in continuation_first steps, doubled up to continuation_most.
  int continuation_first = 4;
  int continuation_most = 16;
  /// Friction continuation: the frictionless equilibrium from the same start, then μ(ψ) raised to
  /// its value in strides of 1/continuation_most, halved where one fails (down to 1/64 of that)
  /// and doubled again after a success, each warm-started from the last. The inverse tries it
  /// first after a stalled attempt; the forward solves after their load continuation.
  /// The friction law has a kink wherever a cable passes straight through a hole (docs/statics.md),
  /// and near a shape with many such passes Newton's direction descends only for tiny steps; the
  /// frictionless problem is smooth there, and each step of μ moves the equilibrium little.
  bool friction_continuation = true;
  /// Where the friction continuation's branch ends short of μ (a fold: its strides shrink to the
  /// narrowest and the next one still fails), return that branch's last equilibrium, friction at
  /// StaticsResult::friction_fraction of its sliding limit at every hole, instead of failing. It is
  /// an equilibrium the holes can hold (static friction: |T_in − T_out| ≤ μ(ψ)·F_N), not the sliding
  /// one, which does not exist on that branch. Off by default: a solve asked for the sliding
  /// equilibrium fails there; the planner's last attempt and the control plant turn it on.
  bool accept_sticking = false;
  /// (inverse) The least-tension rule holds m − d cables of a section at their pretension and
  /// solves the others (docs/statics.md). Where no choice of those spares keeps every driver at or
  /// above its pretension (the choice cycles: a section whose bend points along one of its cables,
  /// the sections coupled by friction and walls), the choice seen whose lowest driver is least
  /// below is the answer, said in the message, when that driver is at most this fraction of its
  /// pretension below it (every cable still taut); further below, Infeasible. 0: never.
  double pretension_shortfall = 0.25;
  /// false: one Newton solve from the start and nothing after it (no cold restart, load,
  /// friction or pseudo-time continuation), for a caller with fallbacks of its own or a time
  /// budget (a control cycle): a solve that goes through the whole chain only to fail costs
  /// about 30 solves.
  bool fallbacks = true;
  StabilityCheck stability = StabilityCheck::Eigenvalue;
  /// (inverse) Also return StaticsResult::sum_sensitivity, ∂q/∂(section sums) at the solution.
  bool sum_sensitivity = false;
  /// Progress: called after every Newton step with (iteration, residual [N·m]).
  std::function<void(int, double)> progress;
  /// @throws InvalidArgument for a non-positive tolerance or iteration count.
  void validate() const;
};

enum class Status {
  Converged,
  MaxIterations,       ///< did not converge within Options::max_iterations
  Stalled,             ///< no step reduced the residual, pseudo-time and continuation included
  Singular,            ///< the Newton system became singular
  Infeasible,          ///< (inverse) no admissible tension set holds the shape
  RatedLoadExceeded,   ///< converged, but a cable's tension exceeds its rated load
};

const char* to_string(Status status);

struct StaticsResult {
  Status status = Status::MaxIterations;
  std::string message;          ///< what happened, naming the section or cable when it failed
  int iterations = 0;
  double residual = 0.0;        ///< max |Q_j| over the free joints at the end [N·m]
  VectorX joint_angles;         ///< q [rad]
  VectorX tensions;             ///< input tension of every cable at its motor [N]
  VectorX displacements;        ///< motor displacement of every cable [m], + pulling in
  VectorX length_changes;       ///< geometric ΔL of every cable [m]
  VectorX stretches;            ///< elastic stretch of every cable, inside and outside the arm [m]
  VectorX contact_moments;      ///< generalized contact force of every coordinate at a limit or on its land [N·m], else 0
  std::vector<bool> at_limit;   ///< per coordinate: resting on an interlock
  /// Per coordinate: held at 0 on its joint's pivot land (model::Joint::land_width; docs/statics.md,
  /// "The pivot land"); its contact_moments entry is then the land's moment λ, |λ| ≤ C·w/2.
  /// Empty when no joint has a land.
  std::vector<bool> on_land;
  /// Per coordinate: the land's capacity C·w/2 at the solution [N·m] (0 without a land); empty when
  /// no joint has a land.
  VectorX land_capacity;
  std::vector<std::string> slack_cables;  ///< (displacement control) cables that went slack
  Isometry3 X_WT = Isometry3::Identity();  ///< tool pose in W
  /// The push of a channel's wall (Load::channels) on each disk it carries: disk index (0 the
  /// base) and force in W [N].
  struct WallForce {
    int disk = 0;
    Vector3 force_W = Vector3::Zero();
  };
  std::vector<WallForce> wall_forces;
  /// The fraction of its sliding limit μ(ψ)·F_N that friction takes at every hole: 1 sliding (the
  /// model of the notes); below 1 the holes hold the arm short of sliding (Options::accept_sticking).
  double friction_fraction = 1.0;
  /// (solve_hold, stick_slip.hpp) where every cable's material is along its holes after the hold:
  /// the start of the next increment. Empty for the sliding solves (sliding_state() gives theirs).
  FrictionState friction_state;
  /// Every disk resting on a Load::walls wall at the solution: which wall, disk (1…, 0 the base),
  /// the contact force λ ≥ 0 [N], the gap g (0 to the tolerance) [m] and the force on the disk in W [N].
  struct WallContact {
    int wall = 0;
    std::string wall_name;
    int disk = 0;
    double force = 0.0;
    double gap = 0.0;
    Vector3 force_W = Vector3::Zero();
  };
  std::vector<WallContact> wall_contacts;
  /// The least gap of any rim to any wall that holds it [m] (+inf without walls), and where.
  double min_wall_gap = std::numeric_limits<double>::infinity();
  int min_wall_gap_disk = -1, min_wall_gap_wall = -1;
  /// λ of every wall candidate (walls.hpp: wall_candidate), for a warm start [N].
  VectorX wall_multipliers;
  bool stability_checked = false;
  bool stable = false;
  double min_stiffness_eigenvalue = 0.0;  ///< when StabilityCheck::Eigenvalue [N·m/rad]
  std::string control_mode;     ///< "tension" or "displacement": the mode the stability refers to
  /// (inverse, when Options::sum_sensitivity) ∂q/∂(section sums) at the solution, one column per
  /// sum: per section in order, its bend towards x (2-DoF sections) then towards y — the order of
  /// the configuration's numbers (θ; θ·cos φ, θ·sin φ). The implicit-function derivative on the
  /// solution's active set: joints on an interlock stay there, spare cables at pretension.
  MatrixX sum_sensitivity;

  /// How the answer was reached (Ceres' Summary): the start, the fallbacks taken, the steps.
  struct Summary {
    bool warm_start = false;         ///< started from a previous result (or a given start), not cold
    bool cold_restart = false;       ///< (inverse) the warm start failed; solved again from the even split
    bool min_map_restart = false;    ///< (tension) the start's active set failed; again from the min-map's
    /// (displacement, mixed) the start failed; solved again from the displacements' kinematic shape
    /// (kinematics::even_split_nearest_length_changes)
    bool kinematic_start = false;
    int continuation_steps = 0;      ///< the load/shape continuation's steps to the answer (0: none)
    int friction_continuation_steps = 0;  ///< the friction continuation's strides to the answer (0: none)
    int solves = 1;                  ///< Newton solves in all, fallbacks and continuation steps included
    int newton_steps = 0;            ///< of the solve that gave the answer
    int line_search_backtracks = 0;
    int levenberg_marquardt_steps = 0;
    int watchdog_steps = 0;          ///< full steps across an active-set change that raised the merit
    int pseudo_time_steps = 0;       ///< pseudo-transient continuation steps (0: Newton alone sufficed)
    int pseudo_time_rejections = 0;  ///< of those, steps retried with a shorter Δτ
    double final_pseudo_time = 0.0;  ///< Δτ at the end of the pseudo-time steps
    std::vector<std::string> stall_reasons;  ///< why the line search handed over to pseudo-time
    std::vector<std::string> attempts;       ///< one line per failed attempt before the answer
  };
  Summary summary;

  bool is_converged() const { return status == Status::Converged || status == Status::RatedLoadExceeded; }
  /// One line: status, iterations, residual, stability.
  std::string brief_report() const;
  /// Several lines: the brief report, then how it was reached (start, fallbacks, continuation,
  /// pseudo-time steps, line search) and the contacts (interlocks, walls, slack cables).
  std::string full_report() const;
};

}  // namespace slender::statics
