#pragma once
/// The statics engine inside (not for other modules): the problem and state of one semismooth
/// Newton solve, the Newton system on its active set, the solve itself, and the fallbacks that
/// continue a failed solve (docs/statics.md, "The engine"). solve_inverse, solve_forward_* and
/// solve_forward (solvers.hpp) are built from these.
#include <string>
#include <vector>

#include "slender/model/robot_model.hpp"
#include "slender/statics/generalized_forces.hpp"
#include "slender/statics/solvers.hpp"
#include "slender/statics/statics_types.hpp"
#include "statics/detail/stick_slip.hpp"

namespace slender::statics::detail {

// Hold: the motors at displacements and the cables' holes stick or slip (stick_slip.hpp); every
// tension is eliminated per cable, so q alone is unknown, as under tension control.
enum class Mode { Inverse, Tension, Displacement, Hold };

// Where a coordinate is: free, resting on its lower or upper limit, or held at 0 on its joint's
// pivot land (Joint::land_width > 0; "The pivot land" in docs/statics.md).
enum class Limit : int { Lower = -1, Free = 0, Upper = 1, Land = 2 };

// One section-sum constraint of the inverse: Σ_{c in coordinates} q_c = target. When all its
// coordinates rest on limits, the one pressing least stays free: with the constraint it is held on
// its limit and its equation Q_c = 0 sets the least tension that keeps the others pressing.
struct ConstraintRow {
  int section = 0;
  std::vector<int> coordinates;
  double target = 0.0;
};

struct Problem {
  Mode mode;
  const model::RobotModel& model;
  Load load;
  std::vector<FrictionDirection> directions;
  DirectionMask mask;
  VectorX given;  // tensions (Tension) or displacements (Displacement)
  std::vector<ConstraintRow> rows;            // Inverse
  std::vector<std::vector<int>> section_cables;  // Inverse: cables anchored at each section
  // The first step keeps the start's own active set (the joints it has on their limits) instead of
  // the min-map's guess from the start's residual. At a warm start — a previous equilibrium — that
  // is the better guess: the min-map of the residual of a different problem moves many joints on
  // and off their interlocks at once (C-c shape, 1° away, tension control: 4 iterations, not 8).
  bool keep_start_set = true;
  // Displacement: the cables held on tension instead (a mixed hold), at these tensions; empty: none.
  std::vector<bool> on_tension = {};
  VectorX held_tensions = {};
  // A stall hands over to Options::pseudo_time_steps of pseudo-transient continuation. Only the
  // last resort of each solve_* sets it, after the warm start, the cold start and the
  // continuation have failed: the pseudo-time steps are slow (each a Newton system), and where
  // the cheaper fallbacks find the equilibrium they find it sooner.
  bool pseudo_time = false;
  // Hold: the stick cables and the friction state the increment starts from.
  const HoldProblem* hold = nullptr;
};

struct State {
  VectorX q;
  VectorX tensions;
  std::vector<Limit> limit;
  std::vector<bool> driver;  // Inverse: cables whose tension is solved for
  VectorX lambda;            // contact force of every wall candidate (walls.hpp) [N]; 0 when not in contact
  // Per coordinate, when a joint has a land: the side its land resists, −side·C·w/2 in Q (+1 for
  // θ > 0, −1 for θ < 0, 0 on the land or without one). Empty when no joint has a land.
  std::vector<signed char> land_side = {};
};

// Everything one Newton iteration needs at the current state.
struct Evaluation {
  ConfigurationTerms terms;
  VectorX tensions;   // input tensions in force at this state
  VectorX Q;          // all generalized forces except contact
  MatrixX dQ_dq;      // total derivative along the mode's dependence of T on q
  MatrixX dQ_dT;      // coordinates × cables
  MatrixX dT_dq;      // Displacement: cables × coordinates
  VectorX compliance; // c_k [m/N]
  VectorX gradient;   // scratch: ∂c_k/∂q
  VectorX spring;     // Displacement: the tension each cable's stretch gives, max(0, (u + ΔL)/c) [N]
  std::vector<bool> slack;
  VectorX gaps;                  // every wall candidate's gap [m] (+inf where its wall does not hold it)
  std::vector<int> contacts;     // the candidates in contact (λ solved for, g = 0 a row)
  MatrixX gap_gradients;         // ∂g/∂q of each contact (contacts × coordinates)
  HoldEvaluation hold;           // Hold: each stick cable's holes
  // The pivot land (when a joint has one): each coordinate's capacity C·w/2 [N·m] (0 without a
  // land); empty when no joint has a land.
  VectorX land_capacity;
};

// The semismooth Newton system on the current active set (primal-dual active set for the
// unilateral contacts): every coordinate is an unknown; a free coordinate's row is Q_c = 0, a
// locked one's is q_c = its limit; in the inverse, the drivers' tensions are unknowns too and each
// section sum adds a row.
struct System {
  std::vector<int> unknown_cables;
  std::vector<int> free_coordinates;
  int contacts = 0;  // wall contacts: their λ are the last unknowns, their gaps the last rows
  VectorX F;   // rows: coordinates (Q_c, or κ·(q_c − limit)), then constraints (Σq − target)
  MatrixX J;
  bool has_jacobian = false;
};

// Scale between generalized forces and angles in the contact test and the merit [N·m/rad].
constexpr double kContactScale = 1.0;

// Under displacement control every tension is an unknown, with a row T_k − spring_k(q) = 0 for each
// cable, weighted by this lever to compare it with the Q rows [m]: Newton on tensions and angles
// together starts from the tensions of a warm start, where eliminating them starts from the
// tensions the warm start's geometry gives the new displacements — stiff cables make those far off.
constexpr double kCableRowWeight = 1e-3;

// A wall contact's row g = 0 is weighted by this force to compare it with the Q rows [N]: a gap of
// 1 µm weighs as much as a 1e-6 N·m imbalance, and the contact converges to tol_q/1 N in metres.
constexpr double kGapRowWeight = 1.0;

// The Newton step of a system: a locked coordinate's row fixes its step (onto its limit), so only
// the free coordinates, the unknown tensions and the rows that are not locks are solved together
// — in the C-c shape about 40 of the 110 coordinates, a dense LU some 20 times smaller.
struct ReducedSystem {
  std::vector<int> rows, columns;
  std::vector<char> locked;
  int n = 0;
  // Kept at the largest size seen, used as n × n blocks: active-set changes resize the system, and
  // reallocating ~100 kB matrices at every change costs page faults.
  MatrixX J_storage, A_storage, JtJ_storage;
  VectorX rhs, x, g;
  Eigen::Ref<MatrixX> J() { return J_storage.topLeftCorner(n, n); }
};

// ---- The Newton system (newton_system.cpp)

void validate_load(const Load& load);

void validate_directions(const model::RobotModel& model, const std::vector<FrictionDirection>& directions);

std::vector<int> joint_of_coordinate(const model::RobotModel& model);

double lower_of(const model::RobotModel& model, const std::vector<int>& joint_of, int c);

double upper_of(const model::RobotModel& model, const std::vector<int>& joint_of, int c);

// Displacement: each cable's spring tension max(0, (u + ΔL)/c) and whether it is slack, from e.terms.
void evaluate_springs(const Problem& p, Evaluation& e);

// Values at the state: tensions in force, Q. Enough for the active set and the merit.
void evaluate_values(const Problem& p, const State& s, Evaluation& e);

// The walls' active set and forces at the state whose values e holds. With `update` (the
// semismooth min-map of the complementarity λ ≥ 0, g ≥ 0, λ·g = 0): a candidate is in contact
// when λ − κ·g > 0 — an open rim reaching through its wall, or a rim in contact still pressed on
// it — and otherwise free, its λ set to 0. Without, the contacts are those with λ > 0 (a warm
// start's). Adds Σ λ·∂g/∂q to Q.
void apply_walls(const Problem& p, const Options& options, State& s, Evaluation& e, bool update);

// Derivatives at the state whose values e holds: ∂Q/∂q along the mode's dependence of T on q, ∂Q/∂T.
void evaluate_derivatives(const Problem& p, const State& s, Evaluation& e);

// The residual F on the state's active set (free coordinates, unknown tensions).
void build_residual(const Problem& p, const State& s, const Evaluation& e, const std::vector<int>& joint_of, System& sys);

// Its Jacobian J = ∂F/∂(q, unknown tensions), from the evaluation's derivatives.
void build_jacobian(const Problem& p, const State& s, const Evaluation& e, System& sys);

double max_abs(const VectorX& v, int from, int to);

void check_stability(const Options& options, const State& s, const MatrixX& dQ_dq, const char* mode, StaticsResult& r);

// Displacement-control stiffness at a state whose tensions were solved otherwise (the inverse):
// the cables become springs at their current stretch.
MatrixX displacement_control_jacobian(const Problem& p, const Evaluation& e);

std::string cable_list(const std::vector<std::string>& names);

// The active set at a state (semismooth min-map): coordinate c is locked on a limit when
// q_c + Q_c/κ lies beyond it, i.e. on the limit the other forces press it there; free otherwise.
// In the inverse a section-sum row keeps its least-pressing coordinate free: held on its limit by
// the others and the sum, its equation Q_c = 0 sets the least tension that keeps the others pressing.
void update_active_set(const Problem& p, const std::vector<int>& joint_of, State& s, const VectorX& Q,
                       const VectorX& land_capacity);

// The inverse's rule for a section-sum row whose coordinates all rest on limits: the one pressing
// least stays free, among those the sum can hold within their limits. Freed, a coordinate takes
// what the sum leaves it, target − Σ the others' limits; one that would be put beyond its own limit
// so cannot be the free one (the sum would hold it there, past its interlock, and the min-map lock
// it again: a loop that used to end in "the equilibrium found puts … beyond its interlock" — a
// section of asymmetric interlocks, four joints on each, its sum 0.02° inside the extreme).
void free_least_pressing(const Problem& p, const std::vector<int>& joint_of, State& s, const VectorX& Q,
                         const VectorX& land_capacity);

void ensure_size(MatrixX& m, int n);

// A locked coordinate's row fixes its step (onto its limit), so only the free coordinates, the
// unknown tensions and the rows that are not locks are solved together — in the C-c shape about 40
// of the 110 coordinates, a dense system some 20 times smaller. Writes the locked steps into delta
// and the rest's system into r; false when it is not square.
bool reduce(const System& sys, int nq, ReducedSystem& r, VectorX& delta);

void scatter(const ReducedSystem& r, const VectorX& x, VectorX& delta);

// The Newton step (NaN when the system is not square).
VectorX newton_step(const System& sys, int nq, ReducedSystem& r);

// ∂q/∂(section-sum targets) at a solution: F(q, T; target) = 0 gives J·∂(q, T)/∂target_r = e_{nq+r}
// (the sum row is Σq − target), on the same reduced system as the Newton step.
MatrixX sum_sensitivity(const System& sys, int nq, int sum_rows, ReducedSystem& r);

// Levenberg–Marquardt steps of the same reduced system for growing damping λ: try(step) says
// whether to stop. Returns whether a step was accepted.
template <typename Try>
bool levenberg_marquardt(const System& sys, int nq, ReducedSystem& r, double max_step, int tries_allowed, Try&& accept) {
  VectorX delta;
  if (!reduce(sys, nq, r, delta) || r.n == 0) return false;
  ensure_size(r.JtJ_storage, r.n);
  ensure_size(r.A_storage, r.n);
  auto JtJ = r.JtJ_storage.topLeftCorner(r.n, r.n);
  JtJ.noalias() = r.J().transpose() * r.J();
  r.g.noalias() = r.J().transpose() * r.rhs;
  double lambda = 1e-8 * std::max(1.0, JtJ.diagonal().maxCoeff());
  for (int tries = 0; tries < tries_allowed; ++tries, lambda *= 10) {
    Eigen::Ref<MatrixX> A = r.A_storage.topLeftCorner(r.n, r.n);
    A = JtJ;
    A.diagonal().array() += lambda;
    const Eigen::LLT<Eigen::Ref<MatrixX>> llt(A);  // in place
    if (llt.info() != Eigen::Success) continue;
    r.x = llt.solve(r.g);
    scatter(r, r.x, delta);
    double big = 0;
    for (int c : sys.free_coordinates) big = std::max(big, std::abs(delta[c]));
    if (!delta.allFinite() || big > max_step) continue;
    if (accept(delta)) return true;
  }
  return false;
}

// ---- The pivot land (land.cpp)

bool has_land(const model::RobotModel& model);

// The value a locked coordinate is held at: its upper or lower limit, or 0 on its land.
double held_value(const model::RobotModel& model, const std::vector<int>& joint_of, int c, Limit limit);

// Each coordinate's land capacity C·w/2 at the state's tensions in force (e.tensions), C the sum of
// the piece tensions T_k·Π_{i≤j}x_i of every cable crossing the joint [N·m]. Nothing without a land.
void evaluate_land(const Problem& p, Evaluation& e);

// The sides of a start's active set: on the land 0 (unless Q is beyond its capacity: then free),
// on an interlock its sign, free the sign of θ (of Q at θ = 0).
void start_land_sides(const model::RobotModel& model, State& s, const VectorX& Q, const VectorX& land_capacity);

// The land at the state, after the active set has been read from Q without it: a joint off its
// land (on the active set's side s; on the land, sgn θ of a partial step) lengthens every cable
// crossing it by (w/2)·s·θ, so ΔL, the pieces' lengths and J_L gain that, Q gains its virtual work
// −s·C·w/2, and the compliances and (displacement control) the springs are evaluated again. The
// derivatives (evaluate_derivatives) then have it through J_L.
void apply_land(const Problem& p, const State& s, Evaluation& e);

// ---- Holds (stick_slip.cpp)

// Hold: the tensions in force at q (each stick cable's holes solved, each sliding cable a spring),
// e.slack, and the cables' generalized forces added to e.Q. A cable whose holes cannot be solved
// makes e.Q NaN (a step that leads there is rejected).
void evaluate_hold_values(const Problem& p, const VectorX& q, Evaluation& e);

// Hold: the cables' part of ∂Q/∂q with the tensions eliminated (each stick cable's slips by the
// implicit function theorem on its stick/slip set), added to e.dQ_dq.
void add_hold_jacobian(const Problem& p, Evaluation& e);

// Hold: each stick cable's holes of `trial` to start their solve from the slips of `from`.
void start_holes_from(const Evaluation& from, Evaluation& trial);

// Hold: the result's displacements (the given ones), stretches and friction state.
void finish_hold(const Problem& p, const Evaluation& e, StaticsResult& r);

// ---- One solve (engine.cpp)

/// The semismooth Newton method on problem p from state s, with the globalisation of Options.
StaticsResult solve(Problem& p, State s, const Options& options, Workspace* workspace);

std::vector<Limit> limits_at(const model::RobotModel& model, const VectorX& q);

void check_start(const model::RobotModel& model, const VectorX& q_start);

// ---- Continuing a failed solve (continuation.cpp)

// The configuration a fraction λ of the way from `from` to `to`: θ of a 1-DoF section, and the
// bending sums θ·cos φ, θ·sin φ of a 2-DoF one, in proportion.
kinematics::SectionConfiguration blended(const model::RobotModel& model, const kinematics::SectionConfiguration& from,
                                         const kinematics::SectionConfiguration& to, double lambda);

Load scaled(const Load& load, double lambda);

// A result reached after `failed`: its attempts and solves count in the answer's summary.
void record_fallback(StaticsResult& next, const StaticsResult& failed);

// Continuation after a failed solve: step(λ, previous) for λ = 1/n, 2/n, … 1, each warm-started
// from the step before, with n = 4, 8, 16 until every step converges (the last may also end
// infeasible: beyond the rated loads is an answer). Returns the failed result if none does.
template <typename Step>
StaticsResult continue_in_steps(StaticsResult failed, const Options& options, Step&& step) {
  for (int steps = options.continuation_first; steps <= options.continuation_most; steps *= 2) {
    StaticsResult previous;
    bool ok = true;
    int iterations = failed.iterations, solves = failed.summary.solves;
    for (int i = 1; i <= steps && ok; ++i) {
      StaticsResult next = step(static_cast<double>(i) / steps, i == 1 ? nullptr : &previous);
      iterations += next.iterations;
      solves += next.summary.solves;
      ok = next.is_converged() || (i == steps && next.status == Status::Infeasible);
      if (!ok) failed.summary.attempts.push_back(fmt::format("continuation in {} steps, step {}: {}", steps, i, next.brief_report()));
      previous = std::move(next);
    }
    failed.iterations = iterations;
    failed.summary.solves = solves;
    if (ok) {
      previous.iterations = iterations;
      record_fallback(previous, failed);
      previous.summary.solves = solves;
      previous.summary.continuation_steps = steps;
      return previous;
    }
  }
  return failed;
}

// The robot with every friction coefficient scaled by λ (0: frictionless).
model::RobotModel with_friction_scaled(const model::RobotModel& model, double lambda);

bool has_friction(const model::RobotModel& model);

// The robot with every pivot land's width scaled by λ (0: no land).
model::RobotModel with_land_scaled(const model::RobotModel& model, double lambda);

// A robot with a pivot land after `failed`: solve(robot, nullptr) on the robot without its land
// (a solve with every fallback), then the land widened in steps of 1/n (continue_in_steps), each
// started at the last equilibrium. Each joint's threshold C·w/2 then grows from 0, so the joints
// come onto and leave their lands a few at a time, where from a cold start the min-map moves
// whole sections on and off them at once and Newton cycles (the C-c shape's inverse at any w).
// Returns `failed`, with the attempt recorded, if the robot without its land does not solve.
template <typename Solve>
StaticsResult continue_land(const model::RobotModel& model, StaticsResult failed, const Options& options, Solve&& solve) {
  const StaticsResult landless = solve(with_land_scaled(model, 0.0), nullptr);
  if (!landless.is_converged()) {
    failed.summary.attempts.push_back("without the land, to start the land's continuation: " + landless.brief_report());
    return failed;
  }
  return continue_in_steps(std::move(failed), options, [&](double lambda, const StaticsResult* previous) {
    return solve(with_land_scaled(model, lambda), previous ? previous : &landless);
  });
}

// Options::friction_continuation after `failed`: solve(robot, start) on the frictionless robot
// from `start` (nullptr: the solve's own cold start), then friction raised in strides of
// 1/continuation_most, halved where a stride fails (down to 1/64 of that) and doubled again after
// a success, each started at the last equilibrium: along the way the equilibrium can
// move by degrees for a tenth of μ, and snap where a branch ends. Returns `failed`, with the attempt
// recorded, if it gets nowhere.
template <typename Solve>
StaticsResult continue_friction(const model::RobotModel& model, StaticsResult failed, const Options& options,
                                const StaticsResult* start, Solve&& solve) {
  auto count = [&](const StaticsResult& r) {
    failed.iterations += r.iterations;
    failed.summary.solves += r.summary.solves;
  };
  StaticsResult current = solve(with_friction_scaled(model, 0.0), start);
  count(current);
  if (!current.is_converged()) {
    failed.summary.attempts.push_back("frictionless, to start the friction continuation: " + current.brief_report());
    return failed;
  }
  const double widest = 1.0 / std::max(1, options.continuation_most);
  const double narrowest = widest / 64.0;
  double at = 0.0, stride = widest;
  int steps = 0;
  while (at < 1.0) {
    const double next = std::min(1.0, at + stride);
    const bool last = next == 1.0;
    StaticsResult solved = last ? solve(model, &current) : solve(with_friction_scaled(model, next), &current);
    count(solved);
    if (solved.is_converged() || (last && solved.status == Status::Infeasible)) {
      current = std::move(solved);
      at = next;
      ++steps;
      stride = std::min(widest, 2 * stride);
      continue;
    }
    if (stride <= narrowest) {
      failed.summary.attempts.push_back(
          fmt::format("friction continuation, at {:.4g} of μ towards {:.4g}: {}", at, next, solved.brief_report()));
      if (!(options.accept_sticking && steps > 0)) return failed;
      // The branch ends here (a fold of the sliding model): its last equilibrium, held by friction
      // short of sliding.
      current.friction_fraction = at;
      const std::string held = fmt::format("friction at {:.1f} % of its sliding limit at every hole: the sliding "
                                           "equilibrium's branch from the frictionless arm ends there",
                                           100 * at);
      current.message = current.message.empty() ? held : held + "; " + current.message;
      break;
    }
    stride /= 2;
  }
  current.iterations = failed.iterations;
  const int solves = failed.summary.solves;
  record_fallback(current, failed);
  current.summary.solves = solves;
  current.summary.friction_continuation_steps = steps;
  return current;
}

}  // namespace slender::statics::detail
