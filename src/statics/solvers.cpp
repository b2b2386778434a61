#include "slender/statics/solvers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <fmt/format.h>

#include "slender/core/units.hpp"
#include "slender/kinematics/cable_kinematics.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/statics/generalized_forces.hpp"
#include "slender/statics/walls.hpp"

namespace slender::statics {

namespace {

enum class Mode { Inverse, Tension, Displacement };

// Where a coordinate is: free, or resting on its lower or upper limit.
enum class Limit : int { Lower = -1, Free = 0, Upper = 1 };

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
};

struct State {
  VectorX q;
  VectorX tensions;
  std::vector<Limit> limit;
  std::vector<bool> driver;  // Inverse: cables whose tension is solved for
  VectorX lambda;            // contact force of every wall candidate (walls.hpp) [N]; 0 when not in contact
};

void validate_load(const Load& load) {
  if (!std::isfinite(load.payload_mass) || load.payload_mass < 0)
    throw InvalidArgument(fmt::format("payload must be zero or positive, got {} kg", load.payload_mass));
  if (!load.tool_force_W.allFinite()) throw InvalidArgument("tool force must be finite");
  if (!load.tool_moment_W.allFinite()) throw InvalidArgument("tool moment must be finite");
  for (size_t i = 0; i < load.channels.size(); ++i) {
    const Channel& c = load.channels[i];
    const std::string which = fmt::format("channel {}", i + 1);
    if (!c.entry_W.allFinite()) throw InvalidArgument(which + ": its entry must be finite");
    if (!c.direction_W.allFinite() || std::abs(c.direction_W.norm() - 1.0) > 1e-9)
      throw InvalidArgument(fmt::format("{}: its direction must be a unit vector, got length {}", which, c.direction_W.norm()));
    if (!(c.length > 0) || !std::isfinite(c.length))
      throw InvalidArgument(fmt::format("{}: its length must be positive, got {} m", which, c.length));
    if (!(c.free_radius >= 0) || !std::isfinite(c.free_radius))
      throw InvalidArgument(fmt::format("{}: its free radius must be zero or positive, got {} m", which, c.free_radius));
    if (!(c.saturation > 0) || !std::isfinite(c.saturation))
      throw InvalidArgument(fmt::format("{}: its saturation depth must be positive, got {} m", which, c.saturation));
    if (!(c.mouth_taper >= 0) || !std::isfinite(c.mouth_taper))
      throw InvalidArgument(fmt::format("{}: its mouth taper must be zero or positive, got {} m", which, c.mouth_taper));
    if (!(c.stiffness > 0) || !std::isfinite(c.stiffness))
      throw InvalidArgument(fmt::format("{}: its wall stiffness must be positive, got {} N/m", which, c.stiffness));
  }
}

void validate_directions(const model::RobotModel& model, const std::vector<FrictionDirection>& directions) {
  if (static_cast<int>(directions.size()) != model.cable_count())
    throw InvalidArgument(fmt::format("expected a friction direction for each of the {} cables, got {}",
                                      model.cable_count(), directions.size()));
}

std::vector<int> joint_of_coordinate(const model::RobotModel& model) {
  std::vector<int> joint_of(model.coordinate_count());
  for (int j = 0; j < model.joint_count(); ++j)
    for (int k = 0; k < model.joints()[j].dof; ++k) joint_of[model.joints()[j].coordinate + k] = j;
  return joint_of;
}

double lower_of(const model::RobotModel& model, const std::vector<int>& joint_of, int c) {
  return model.joints()[joint_of[c]].lower;
}
double upper_of(const model::RobotModel& model, const std::vector<int>& joint_of, int c) {
  return model.joints()[joint_of[c]].upper;
}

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
};

// Values at the state: tensions in force, Q. Enough for the active set and the merit.
void evaluate_values(const Problem& p, const State& s, Evaluation& e) {
  const auto& model = p.model;
  const int m = model.cable_count();
  evaluate_terms(model, s.q, p.load, p.mask, false, e.terms);
  e.compliance.resize(m);
  for (int k = 0; k < m; ++k) e.compliance[k] = stretch_compliance(model, e.terms, k, p.directions[k]);
  e.slack.assign(m, false);
  if (p.mode == Mode::Displacement) {
    e.spring.resize(m);
    for (int k = 0; k < m; ++k) {
      if (!p.on_tension.empty() && p.on_tension[k]) {
        e.spring[k] = p.held_tensions[k];  // its row: T_k − its held tension
        continue;
      }
      const double raw = (p.given[k] + e.terms.delta_L[k]) / e.compliance[k];
      e.slack[k] = raw <= 0;
      e.spring[k] = e.slack[k] ? 0.0 : raw;
    }
  }
  e.tensions = p.mode == Mode::Tension ? p.given : s.tensions;
  e.Q = e.terms.Q_passive;
  add_cable_forces(model, e.terms, e.tensions, p.directions, e.Q);
  if (!p.load.walls.empty()) evaluate_wall_gaps(model, p.load, e.terms, e.gaps);
}

// The walls' active set and forces at the state whose values e holds. With `update` (the
// semismooth min-map of the complementarity λ ≥ 0, g ≥ 0, λ·g = 0): a candidate is in contact
// when λ − κ·g > 0 — an open rim reaching through its wall, or a rim in contact still pressed on
// it — and otherwise free, its λ set to 0. Without, the contacts are those with λ > 0 (a warm
// start's). Adds Σ λ·∂g/∂q to Q.
void apply_walls(const Problem& p, const Options& options, State& s, Evaluation& e, bool update) {
  e.contacts.clear();
  if (p.load.walls.empty()) return;
  const int nq = p.model.coordinate_count();
  for (int i = 0; i < e.gaps.size(); ++i) {
    const bool held = std::isfinite(e.gaps[i]);
    const bool contact = held && (update ? s.lambda[i] - options.wall_activation_stiffness * e.gaps[i] > 0 : s.lambda[i] > 0);
    if (contact) e.contacts.push_back(i);
    else s.lambda[i] = 0.0;
  }
  e.gap_gradients.resize(static_cast<Eigen::Index>(e.contacts.size()), nq);
  VectorX gradient(nq);
  for (size_t a = 0; a < e.contacts.size(); ++a) {
    wall_gap_gradient(p.model, p.load, e.terms, e.contacts[a], gradient);
    e.gap_gradients.row(static_cast<Eigen::Index>(a)) = gradient.transpose();
    e.Q += s.lambda[e.contacts[a]] * gradient;
  }
}

// Derivatives at the state whose values e holds: ∂Q/∂q along the mode's dependence of T on q, ∂Q/∂T.
void evaluate_derivatives(const Problem& p, const State& s, Evaluation& e) {
  const auto& model = p.model;
  const int m = model.cable_count(), nq = model.coordinate_count();
  add_derivatives(model, s.q, p.load, p.mask, e.terms);
  e.dQ_dq = e.terms.dQ_passive;
  add_cable_force_jacobian(model, e.terms, e.tensions, p.directions, e.dQ_dq);
  cable_force_tension_jacobian(model, e.terms, p.directions, e.dQ_dT);
  if (!e.contacts.empty()) {
    // The contacts' forces λ·∂g/∂q change with q through the rims' poses and the arm's motion.
    VectorX gradient(nq);
    Vector6 W;
    Matrix6 H;
    for (int i : e.contacts) {
      wall_gap_gradient(model, p.load, e.terms, i, gradient, &W, &H);
      add_wall_hessian(model, s.q, e.terms, i, s.lambda[i], W, H, e.dQ_dq);
    }
  }
  if (p.mode != Mode::Displacement) return;
  e.dT_dq.setZero(m, nq);
  e.gradient.resize(nq);
  for (int k = 0; k < m; ++k) {
    if (e.slack[k] || (!p.on_tension.empty() && p.on_tension[k])) continue;
    stretch_compliance_gradient(model, e.terms, k, p.directions[k], e.gradient);
    e.dT_dq.row(k) = (e.terms.J_L.row(k) - e.spring[k] * e.gradient.transpose()) / e.compliance[k];
  }
}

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

// The residual F on the state's active set (free coordinates, unknown tensions).
void build_residual(const Problem& p, const State& s, const Evaluation& e, const std::vector<int>& joint_of, System& sys) {
  const auto& model = p.model;
  const int nq = model.coordinate_count();
  sys.unknown_cables.clear();
  sys.free_coordinates.clear();
  sys.has_jacobian = false;
  const int m = model.cable_count();
  const bool cable_rows = p.mode == Mode::Displacement;
  for (int k = 0; k < m; ++k)
    if (cable_rows || (p.mode == Mode::Inverse && s.driver[k])) sys.unknown_cables.push_back(k);
  const int nr = static_cast<int>(p.rows.size());
  const int cable_end = nq + nr + (cable_rows ? m : 0);
  sys.contacts = static_cast<int>(e.contacts.size());
  sys.F.resize(cable_end + sys.contacts);
  for (int a = 0; a < sys.contacts; ++a) sys.F[cable_end + a] = kGapRowWeight * e.gaps[e.contacts[a]];
  for (int c = 0; c < nq; ++c) {
    const auto& j = model.joints()[joint_of[c]];
    if (s.limit[c] == Limit::Free) {
      sys.free_coordinates.push_back(c);
      sys.F[c] = e.Q[c];
    } else {
      sys.F[c] = kContactScale * (s.q[c] - (s.limit[c] == Limit::Upper ? j.upper : j.lower));
    }
  }
  for (size_t r = 0; r < p.rows.size(); ++r) {
    double sum = 0;
    for (int c : p.rows[r].coordinates) sum += s.q[c];
    sys.F[nq + static_cast<int>(r)] = sum - p.rows[r].target;
  }
  if (cable_rows)
    for (int k = 0; k < m; ++k) sys.F[nq + nr + k] = kCableRowWeight * (s.tensions[k] - e.spring[k]);
}

// Its Jacobian J = ∂F/∂(q, unknown tensions), from the evaluation's derivatives.
void build_jacobian(const Problem& p, const State& s, const Evaluation& e, System& sys) {
  const int nq = p.model.coordinate_count();
  const int nc = static_cast<int>(sys.unknown_cables.size());
  const int nu = nq + nc + sys.contacts;
  sys.J.setZero(sys.F.size(), nu);
  for (int c = 0; c < nq; ++c) {
    if (s.limit[c] != Limit::Free) {
      sys.J(c, c) = kContactScale;
      continue;
    }
    sys.J.row(c).head(nq) = e.dQ_dq.row(c);
    for (size_t u = 0; u < sys.unknown_cables.size(); ++u)
      sys.J(c, nq + static_cast<int>(u)) = e.dQ_dT(c, sys.unknown_cables[u]);
    for (int a = 0; a < sys.contacts; ++a) sys.J(c, nq + nc + a) = e.gap_gradients(a, c);
  }
  const int gap_rows = static_cast<int>(sys.F.size()) - sys.contacts;
  for (int a = 0; a < sys.contacts; ++a) sys.J.row(gap_rows + a).head(nq) = kGapRowWeight * e.gap_gradients.row(a);
  const int nr = static_cast<int>(p.rows.size());
  for (int r = 0; r < nr; ++r)
    for (int c : p.rows[r].coordinates) sys.J(nq + r, c) = 1.0;
  if (p.mode == Mode::Displacement)
    for (int k = 0; k < p.model.cable_count(); ++k) {
      sys.J(nq + nr + k, nq + k) = kCableRowWeight;
      if (!e.slack[k]) sys.J.row(nq + nr + k).head(nq) = -kCableRowWeight * e.dT_dq.row(k);
    }
  sys.has_jacobian = true;
}

double max_abs(const VectorX& v, int from, int to) {
  double m = 0;
  for (int i = from; i < to; ++i) m = std::max(m, std::abs(v[i]));
  return m;
}

// Symmetric stiffness over the free coordinates under the given control, −sym(∂Q/∂q).
MatrixX free_stiffness(const State& s, const MatrixX& dQ_dq) {
  std::vector<int> free;
  for (int c = 0; c < static_cast<int>(s.limit.size()); ++c)
    if (s.limit[c] == Limit::Free) free.push_back(c);
  MatrixX K(free.size(), free.size());
  for (size_t a = 0; a < free.size(); ++a)
    for (size_t b = 0; b < free.size(); ++b) K(a, b) = -0.5 * (dQ_dq(free[a], free[b]) + dQ_dq(free[b], free[a]));
  return K;
}

void check_stability(const Options& options, const State& s, const MatrixX& dQ_dq, const char* mode, StaticsResult& r) {
  r.control_mode = mode;
  if (options.stability == StabilityCheck::None) return;
  const MatrixX K = free_stiffness(s, dQ_dq);
  r.stability_checked = true;
  if (K.rows() == 0) {
    r.stable = true;  // every joint rests on an interlock
    return;
  }
  if (options.stability == StabilityCheck::Eigenvalue) {
    Eigen::SelfAdjointEigenSolver<MatrixX> eig(K, Eigen::EigenvaluesOnly);
    r.min_stiffness_eigenvalue = eig.eigenvalues()[0];
    r.stable = r.min_stiffness_eigenvalue > 0;
  } else {
    Eigen::LLT<MatrixX> llt(K);
    r.stable = llt.info() == Eigen::Success;
  }
}

// Displacement-control stiffness at a state whose tensions were solved otherwise (the inverse):
// the cables become springs at their current stretch.
MatrixX displacement_control_jacobian(const Problem& p, const Evaluation& e) {
  const auto& model = p.model;
  const int m = model.cable_count(), nq = model.coordinate_count();
  MatrixX dT_dq = MatrixX::Zero(m, nq);
  VectorX gradient(nq);
  for (int k = 0; k < m; ++k) {
    if (e.tensions[k] <= 0 || (!p.on_tension.empty() && p.on_tension[k])) continue;
    stretch_compliance_gradient(model, e.terms, k, p.directions[k], gradient);
    dT_dq.row(k) = (e.terms.J_L.row(k) - e.tensions[k] * gradient.transpose()) / e.compliance[k];
  }
  MatrixX J = e.dQ_dq;
  J.noalias() += e.dQ_dT * dT_dq;
  return J;
}

std::string cable_list(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// The active set at a state (semismooth min-map): coordinate c is locked on a limit when
// q_c + Q_c/κ lies beyond it, i.e. on the limit the other forces press it there; free otherwise.
// In the inverse a section-sum row keeps its least-pressing coordinate free: held on its limit by
// the others and the sum, its equation Q_c = 0 sets the least tension that keeps the others pressing.
void free_least_pressing(const Problem& p, const std::vector<int>& joint_of, State& s, const VectorX& Q);

void update_active_set(const Problem& p, const std::vector<int>& joint_of, State& s, const VectorX& Q) {
  const auto& model = p.model;
  for (int c = 0; c < model.coordinate_count(); ++c) {
    const auto& j = model.joints()[joint_of[c]];
    const double z = s.q[c] + Q[c] / kContactScale;
    s.limit[c] = z >= j.upper ? Limit::Upper : z <= j.lower ? Limit::Lower : Limit::Free;
  }
  free_least_pressing(p, joint_of, s, Q);
}

// The inverse's rule for a section-sum row whose coordinates all rest on limits: the one pressing
// least stays free, among those the sum can hold within their limits. Freed, a coordinate takes
// what the sum leaves it, target − Σ the others' limits; one that would be put beyond its own limit
// so cannot be the free one (the sum would hold it there, past its interlock, and the min-map lock
// it again: a loop that used to end in "the equilibrium found puts … beyond its interlock" — a
// section of asymmetric interlocks, four joints on each, its sum 0.02° inside the extreme).
void free_least_pressing(const Problem& p, const std::vector<int>& joint_of, State& s, const VectorX& Q) {
  const auto& model = p.model;
  constexpr double kWithin = 1e-12;  // [rad]
  for (const auto& row : p.rows) {
    bool all_locked = true;
    double locked_sum = 0;
    for (int c : row.coordinates) {
      if (s.limit[c] == Limit::Free) {
        all_locked = false;
        break;
      }
      locked_sum += s.limit[c] == Limit::Upper ? upper_of(model, joint_of, c) : lower_of(model, joint_of, c);
    }
    if (!all_locked) continue;
    int least = -1, least_admissible = -1;
    double least_pressure = std::numeric_limits<double>::infinity(), least_admissible_pressure = least_pressure;
    for (int c : row.coordinates) {
      const auto& j = model.joints()[joint_of[c]];
      const double z = s.q[c] + Q[c] / kContactScale;
      const double pressure = s.limit[c] == Limit::Upper ? z - j.upper : j.lower - z;
      const double at = s.limit[c] == Limit::Upper ? upper_of(model, joint_of, c) : lower_of(model, joint_of, c);
      const double implied = row.target - (locked_sum - at);
      const bool admissible = implied >= lower_of(model, joint_of, c) - kWithin && implied <= upper_of(model, joint_of, c) + kWithin;
      if (pressure < least_pressure) {
        least_pressure = pressure;
        least = c;
      }
      if (admissible && pressure < least_admissible_pressure) {
        least_admissible_pressure = pressure;
        least_admissible = c;
      }
    }
    if (least_admissible >= 0) least = least_admissible;
    if (least >= 0) s.limit[least] = Limit::Free;
  }
}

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

void ensure_size(MatrixX& m, int n) {
  if (m.rows() < n || m.cols() < n) m.resize(std::max<Eigen::Index>(n, m.rows()), std::max<Eigen::Index>(n, m.cols()));
}

// A locked coordinate's row fixes its step (onto its limit), so only the free coordinates, the
// unknown tensions and the rows that are not locks are solved together — in the C-c shape about 40
// of the 110 coordinates, a dense system some 20 times smaller. Writes the locked steps into delta
// and the rest's system into r; false when it is not square.
bool reduce(const System& sys, int nq, ReducedSystem& r, VectorX& delta) {
  const int ne = static_cast<int>(sys.F.size()), nu = static_cast<int>(sys.J.cols());
  delta.setZero(nu);
  r.rows.clear();
  r.columns.clear();
  r.locked.assign(nq, 1);
  for (int c : sys.free_coordinates) r.locked[c] = 0;
  for (int c = 0; c < nq; ++c) {
    if (r.locked[c]) {
      delta[c] = -sys.F[c] / sys.J(c, c);
    } else {
      r.rows.push_back(c);
      r.columns.push_back(c);
    }
  }
  for (int i = nq; i < ne; ++i) r.rows.push_back(i);
  for (int u = nq; u < nu; ++u) r.columns.push_back(u);
  if (r.rows.size() != r.columns.size()) return false;
  r.n = static_cast<int>(r.rows.size());
  ensure_size(r.J_storage, r.n);
  r.rhs.resize(r.n);
  auto J = r.J();
  for (int a = 0; a < r.n; ++a) {
    const int row = r.rows[a];
    double rhs = -sys.F[row];
    for (int c = 0; c < nq; ++c)
      if (r.locked[c]) rhs -= sys.J(row, c) * delta[c];
    r.rhs[a] = rhs;
  }
  // Column by column: both matrices are column-major.
  for (int b = 0; b < r.n; ++b) {
    const auto column = sys.J.col(r.columns[b]);
    for (int a = 0; a < r.n; ++a) J(a, b) = column[r.rows[a]];
  }
  return true;
}

void scatter(const ReducedSystem& r, const VectorX& x, VectorX& delta) {
  for (int b = 0; b < r.n; ++b) delta[r.columns[b]] = x[b];
}

// The Newton step (NaN when the system is not square).
VectorX newton_step(const System& sys, int nq, ReducedSystem& r) {
  VectorX delta;
  if (!reduce(sys, nq, r, delta)) return VectorX::Constant(sys.J.cols(), std::numeric_limits<double>::quiet_NaN());
  if (r.n == 0) return delta;
  Eigen::Ref<MatrixX> J = r.J();
  const Eigen::PartialPivLU<Eigen::Ref<MatrixX>> lu(J);  // in place
  r.x = lu.solve(r.rhs);
  scatter(r, r.x, delta);
  return delta;
}

// ∂q/∂(section-sum targets) at a solution: F(q, T; target) = 0 gives J·∂(q, T)/∂target_r = e_{nq+r}
// (the sum row is Σq − target), on the same reduced system as the Newton step.
MatrixX sum_sensitivity(const System& sys, int nq, int sum_rows, ReducedSystem& r) {
  MatrixX S = MatrixX::Zero(nq, sum_rows);
  VectorX delta;
  if (!reduce(sys, nq, r, delta) || r.n == 0) return S;
  Eigen::Ref<MatrixX> J = r.J();
  const Eigen::PartialPivLU<Eigen::Ref<MatrixX>> lu(J);
  VectorX rhs = VectorX::Zero(r.n);
  for (int a = 0; a < r.n; ++a) {
    const int row = r.rows[a] - nq;
    if (row < 0 || row >= sum_rows) continue;
    rhs.setZero();
    rhs[a] = 1.0;
    const VectorX x = lu.solve(rhs);
    for (int b = 0; b < r.n; ++b)
      if (r.columns[b] < nq) S(r.columns[b], row) = x[b];
  }
  return S;
}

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

}  // namespace

struct Workspace::Buffers {
  Evaluation e, et;
  System sys, st;
  State trial;
  ReducedSystem reduced;
};
Workspace::Workspace() : buffers_(std::make_unique<Buffers>()) {}
Workspace::~Workspace() = default;

namespace {

StaticsResult solve(Problem& p, State s, const Options& options, Workspace* workspace) {
  options.validate();
  validate_load(p.load);
  validate_directions(p.model, p.directions);
  const auto& model = p.model;
  const int nq = model.coordinate_count(), m = model.cable_count();
  const auto joint_of = joint_of_coordinate(model);
  const double tol_q = options.residual_tolerance, tol_c = options.constraint_tolerance;
  constexpr double kConstraintWeight = 1.0;  // N·m per rad, to compare constraint rows with Q rows

  validate_walls(p.load.walls);
  const int candidates = wall_candidate_count(model, p.load);
  if (s.lambda.size() != candidates) s.lambda.setZero(candidates);

  StaticsResult result;
  // Buffers for the current state and a trial step, kept across iterations and, with a caller's
  // workspace, across solves (no reallocation in a warm solve).
  Workspace local;
  Workspace::Buffers& b = (workspace ? *workspace : local).buffers();
  Evaluation& e = b.e;
  Evaluation& et = b.et;
  System& sys = b.sys;
  System& st = b.st;
  State& trial = b.trial;
  trial = s;
  std::set<std::vector<bool>> visited_driver_sets{s.driver};
  // (inverse) Of the converged choices of spare cables whose drivers do not all reach their
  // pretension, the one least below: its state, lowest driver and shortfall (a fraction).
  // The sections whose choice is kept (no more swaps) because their drivers can't all be held.
  State best_choice;
  int best_lowest = -1;
  double best_shortfall = std::numeric_limits<double>::infinity();
  std::vector<bool> frozen(model.section_count(), false);
  bool converged = false;
  int iteration = 0;
  int watchdog_budget = options.watchdog_steps;  // non-monotone full steps allowed per solve
  int limit_retries = options.limit_retries;     // convergences past an interlock handed back to the active set
  double pseudo_dt = 0.0;  // > 0: pseudo-transient continuation with this Δτ
  VectorX shift;           // its D/Δτ per coordinate
  StaticsResult::Summary summary;
  std::string past_limit;   // the last of them, said if the solve then fails
  std::string failure;
  Status failure_status = Status::MaxIterations;

  auto merit = [&](const System& sy) {
    return 0.5 * (sy.F.head(nq).squaredNorm() + (kConstraintWeight * sy.F.tail(sy.F.size() - nq)).squaredNorm());
  };
  auto residual_of = [&](const System& sy) {
    double r = 0;
    for (int c : sy.free_coordinates) r = std::max(r, std::abs(sy.F[c]));
    return r;
  };
  const int constraint_end = nq + static_cast<int>(p.rows.size());
  // "residual r N·m", and the other rows where they are what is unmet: a stall with the free joints
  // balanced (or all on interlocks) is still a stall, and its message says which rows it is in.
  auto residual_text = [&](const System& sy) {
    std::string text = fmt::format("residual {:.3e} N·m", residual_of(sy));
    const double sums = max_abs(sy.F, nq, constraint_end);
    const double cables = max_abs(sy.F, constraint_end, static_cast<int>(sy.F.size())) / kCableRowWeight;
    if (sums > tol_c) text += fmt::format(", a section sum {:.3e} rad off", sums);
    if (cables > tol_q / kCableRowWeight) text += fmt::format(", a cable's tension {:.3e} N off its stretch's", cables);
    return text;
  };
  auto is_small = [&](const System& sy) {
    // Free joints balanced, locked joints exactly on their limits, section sums met, every tension
    // its cable's stretch (to tol_q/kCableRowWeight: 1e-8 N at the default tolerance).
    return residual_of(sy) <= tol_q && max_abs(sy.F, 0, nq) <= std::max(tol_q, 1e-14) &&
           max_abs(sy.F, nq, constraint_end) <= tol_c &&
           max_abs(sy.F, constraint_end, static_cast<int>(sy.F.size())) <= tol_q;
  };
  // Values, active set and residual at a state; its Jacobian only when a step is taken from it.
  auto prepare = [&](State& state, Evaluation& ev, System& sy) {
    evaluate_values(p, state, ev);
    apply_walls(p, options, state, ev, true);
    update_active_set(p, joint_of, state, ev.Q);
    build_residual(p, state, ev, joint_of, sy);
  };
  auto linearize = [&](const State& state, Evaluation& ev, System& sy) {
    if (sy.has_jacobian) return;
    evaluate_derivatives(p, state, ev);
    build_jacobian(p, state, ev, sy);
  };
  // Stagnation: the merit ten iterations ago, to stop a solve that no longer makes progress.
  std::vector<double> merit_history;

  if (!p.keep_start_set) {
    prepare(s, e, sys);
  } else {
    evaluate_values(p, s, e);
    // The walls' min-map even here: a warm start's contacts stay (λ > 0), and a disk the new
    // problem puts through a wall comes onto it.
    apply_walls(p, options, s, e, true);
    free_least_pressing(p, joint_of, s, e.Q);
    build_residual(p, s, e, joint_of, sys);
  }
  while (true) {
    if (is_small(sys)) {
      // Converged on this active set. The inverse's spare cables: the driver furthest below its
      // pretension becomes a spare, a spare of its section drives.
      bool changed = false;
      if (p.mode == Mode::Inverse) {
        {
          // This choice's lowest driver outside the frozen sections, for the case that no choice
          // holds every cable (below).
          int lowest = -1;
          double shortfall = 0.0;  // as a fraction of its pretension
          for (int k = 0; k < m; ++k) {
            const double below = (model.cables()[k].pretension - s.tensions[k]) / model.cables()[k].pretension;
            if (s.driver[k] && !frozen[model.cables()[k].section] && below > shortfall) {
              shortfall = below;
              lowest = k;
            }
          }
          if (lowest >= 0 && shortfall < best_shortfall) {
            best_shortfall = shortfall;
            best_lowest = lowest;
            best_choice = s;
          }
        }
        // In every section but the frozen ones, the driver furthest below its pretension becomes
        // a spare and a spare of that section drives.
        for (int sec = 0; sec < model.section_count() && failure.empty(); ++sec) {
          if (frozen[sec]) continue;
          int low = -1;
          double low_by = 1e-9;
          for (int k : p.section_cables[sec]) {
            const double below = model.cables()[k].pretension - s.tensions[k];
            if (s.driver[k] && below > low_by) {
              low_by = below;
              low = k;
            }
          }
          if (low < 0) continue;
          int replacement = -1;
          for (int other : p.section_cables[sec])
            if (!s.driver[other]) {
              replacement = other;
              break;
            }
          if (replacement < 0) {
            failure = fmt::format("section {} cannot be held: cable {} would need {:.2f} N, below its pretension {:.1f} N",
                                  sec + 1, model.cables()[low].name, model.cables()[low].pretension - low_by,
                                  model.cables()[low].pretension);
            break;
          }
          s.driver[low] = false;
          s.tensions[low] = model.cables()[low].pretension;
          s.driver[replacement] = true;
          changed = true;
        }
        // A choice of spares seen before: no choice holds every driver at or above its pretension
        // (a section whose bend points along one of its cables, where the friction and the walls
        // couple the sections: each choice leaves another driver a little below). Of the choices
        // seen, the one whose lowest driver is least below is an equilibrium with every cable taut
        // if that is within Options::pretension_shortfall of its pretension: that driver's section
        // keeps its choice (the result says so), the others go on choosing theirs.
        if (failure.empty() && changed && !visited_driver_sets.insert(s.driver).second) {
          const auto& c = model.cables()[best_lowest];
          if (best_shortfall <= options.pretension_shortfall) {
            s = best_choice;
            frozen[c.section] = true;
            visited_driver_sets = {s.driver};
            best_shortfall = std::numeric_limits<double>::infinity();
            merit_history.clear();
            prepare(s, e, sys);
            continue;
          }
          failure = fmt::format("no choice of spare cables keeps every tension at or above its pretension (the closest "
                                "leaves cable {} at {:.2f} N, {:.0f} % below its pretension {:.1f} N)",
                                c.name, best_choice.tensions[best_lowest], 100 * best_shortfall, c.pretension);
        }
        if (!failure.empty()) {
          failure_status = Status::Infeasible;
          break;
        }
      }
      if (!changed) {
        // An equilibrium with a joint past its interlock is no answer (a section sum can hold a
        // coordinate there when its row's active set is wrong). At a loose residual tolerance a
        // free joint can also have converged a hair past its limit before the active set caught
        // it: let the active set take it and go on, a few times, before saying so.
        int past = -1;
        for (int c = 0; c < nq && past < 0; ++c) {
          const auto& j = model.joints()[joint_of[c]];
          if (s.q[c] > j.upper + 1e-9 || s.q[c] < j.lower - 1e-9) past = c;
        }
        if (past >= 0 && limit_retries > 0 && iteration < options.max_iterations) {
          --limit_retries;
          // Should the steps that follow fail, this is what to say.
          past_limit = fmt::format("the equilibrium found puts {} at {:.4f}°, beyond its interlock",
                                   kinematics::joint_label(model, joint_of[past]), units::rad_to_deg(s.q[past]));
          // The active set of this state, not of the last step's: the min-map puts the joint on
          // its interlock (and frees instead what its section sum can hold). A Newton step on the
          // old set first would only raise the merit from its converged value and stall.
          merit_history.clear();
          prepare(s, e, sys);
          continue;
        }
        if (past >= 0)
          failure = fmt::format("the equilibrium found puts {} at {:.4f}°, beyond its interlock",
                                kinematics::joint_label(model, joint_of[past]), units::rad_to_deg(s.q[past]));
        converged = failure.empty();
        break;
      }
      merit_history.clear();  // the spares changed: a new problem
      prepare(s, e, sys);
      continue;
    }
    if (pseudo_dt <= 0 && iteration >= options.max_iterations) break;
    ++iteration;
    linearize(s, e, sys);
    if (sys.J.rows() != sys.J.cols()) {
      failure = fmt::format("internal: {} equations for {} unknowns", sys.J.rows(), sys.J.cols());
      failure_status = Status::Singular;
      break;
    }
    // A trial from s along step, scaled; its values, active set and merit in (trial, et, st).
    auto try_step = [&](const VectorX& step, double scale) {
      trial.q = s.q + scale * step.head(nq);
      for (int c = 0; c < nq; ++c)  // exactly onto a limit, not a rounding error past it
        if (s.limit[c] != Limit::Free && scale == 1.0)
          trial.q[c] = s.limit[c] == Limit::Upper ? upper_of(model, joint_of, c) : lower_of(model, joint_of, c);
      const int nc = static_cast<int>(sys.unknown_cables.size());
      for (int u = 0; u < nc; ++u)
        trial.tensions[sys.unknown_cables[u]] = s.tensions[sys.unknown_cables[u]] + scale * step[nq + u];
      trial.lambda = s.lambda;
      for (int a = 0; a < sys.contacts; ++a) trial.lambda[e.contacts[a]] = s.lambda[e.contacts[a]] + scale * step[nq + nc + a];
      prepare(trial, et, st);
      return merit(st);
    };
    // Step limit on the free coordinates (locked ones move onto their limits).
    auto step_scale = [&](const VectorX& step) {
      double biggest = 0;
      for (int c : sys.free_coordinates) biggest = std::max(biggest, std::abs(step[c]));
      return biggest > options.max_step ? options.max_step / biggest : 1.0;
    };
    auto accept = [&] {
      s = trial;
      std::swap(e, et);
      std::swap(sys, st);
      if (options.progress) options.progress(iteration, residual_of(sys));
    };
    const double f0 = merit(sys);
    trial = s;
    if (pseudo_dt > 0) {
      // Pseudo-transient continuation: the implicit Euler step of the arm's overdamped motion
      // D·q̇ = Q(q), i.e. Q(q) − D/Δτ·(q − q_k) = 0 linearised at q_k: it goes downhill in the
      // arm's energy from wherever it is, through the stretches where the residual's merit has a
      // local minimum that is no equilibrium. D/Δτ → 0 as Δτ grows: Newton's steps at the end.
      ++summary.pseudo_time_steps;
      shift.setZero(nq);
      for (int c : sys.free_coordinates)
        shift[c] = std::max(std::abs(e.dQ_dq(c, c)), options.pseudo_time_least_damping) / pseudo_dt;
      for (int c : sys.free_coordinates) sys.J(c, c) -= shift[c];
      // A wall a rim has gone through is approached at the same pace, Δτ/(1 + Δτ) of its gap per
      // step: asked to close all of it at once while the damping holds the arm back, the step
      // would give the contact an unbounded force.
      const double pace = pseudo_dt / (1 + pseudo_dt);
      sys.F.tail(sys.contacts) *= pace;
      VectorX step = newton_step(sys, nq, b.reduced);
      const double r0 = std::sqrt(2 * f0);
      double r1 = HUGE_VAL;
      if (step.allFinite() && (sys.J * step + sys.F).norm() <= 1e-6 * (1 + sys.F.norm())) {
        r1 = std::sqrt(2 * try_step(step, step_scale(step)));
      } else {
        // Contacts and section sums that hold the same motion twice (a section lying along a
        // wall) make the system singular: the least-squares step of the same system instead.
        levenberg_marquardt(sys, nq, b.reduced, options.max_step, options.levenberg_marquardt_tries,
                            [&](const VectorX& lm_step) {
                              r1 = std::sqrt(2 * try_step(lm_step, 1.0));
                              return r1 <= options.pseudo_time_rise * std::max(r0, 1e-300);
                            });
      }
      sys.F.tail(sys.contacts) /= pace;
      for (int c : sys.free_coordinates) sys.J(c, c) += shift[c];
      if (!(r1 <= options.pseudo_time_rise * std::max(r0, 1e-300))) {
        pseudo_dt /= options.pseudo_time_growth;  // too long a pseudo-time step: shorter
        ++summary.pseudo_time_rejections;
      } else {
        pseudo_dt *= std::clamp(r0 / std::max(r1, 1e-300), 1.0 / options.pseudo_time_growth, options.pseudo_time_growth);
        accept();
      }
      summary.final_pseudo_time = pseudo_dt;
      if (summary.pseudo_time_steps >= options.pseudo_time_steps || !(pseudo_dt > 1e-300)) {
        failure = fmt::format("stalled at {}: {} pseudo-time steps reached no equilibrium (Δτ {:.2e})",
                              residual_text(sys), summary.pseudo_time_steps, pseudo_dt);
        failure_status = Status::Stalled;
        break;
      }
      continue;
    }
    // The first stall hands over to the pseudo-time steps (when allowed), the second stops.
    auto stall = [&](const std::string& why) {
      if (p.pseudo_time && options.pseudo_time_steps > 0 && summary.pseudo_time_steps == 0) {
        pseudo_dt = options.pseudo_time_initial;
        summary.stall_reasons.push_back(why);
        merit_history.clear();
        return false;
      }
      failure = why;
      failure_status = Status::Stalled;
      return true;
    };
    const VectorX delta = newton_step(sys, nq, b.reduced);
    // A singular system (contacts and section sums that hold the same motion twice, a section
    // that its cables cannot move): no Newton step, the Levenberg–Marquardt steps below.
    const bool singular = !delta.allFinite() || (sys.J * delta + sys.F).norm() > 1e-6 * (1 + sys.F.norm());
    double a = singular ? 0.0 : step_scale(delta);
    bool decreased = false;
    for (int tries = 0; tries < (singular ? 0 : options.line_search_halvings); ++tries, a *= 0.5) {
      const double f = try_step(delta, a);
      // A full step that changes the active set (interlocks, walls) is taken unless it makes the
      // residual much worse (a watchdog: the merit is not smooth across such a change).
      const bool set_changed = a == 1.0 && (trial.limit != s.limit || et.contacts != e.contacts) && watchdog_budget > 0;
      if (f <= (1 - options.armijo * a) * f0 || (set_changed && f < options.watchdog_growth * f0)) {
        if (set_changed && f > f0) {
          --watchdog_budget;
          ++summary.watchdog_steps;
        }
        decreased = true;
        break;
      }
      ++summary.line_search_backtracks;
    }
    if (!decreased) {
      // Newton's direction does not descend (a nearly singular system, e.g. near a buckling
      // bifurcation of a section): Levenberg–Marquardt steps on the same residual instead.
      decreased = levenberg_marquardt(sys, nq, b.reduced, options.max_step, options.levenberg_marquardt_tries,
                                      [&](const VectorX& step) { return try_step(step, 1.0) < f0; });
      summary.levenberg_marquardt_steps += decreased;
      if (!decreased) {
        if (stall(singular ? fmt::format("the Newton system is singular at residual {:.3e} N·m ({} free coordinates, "
                                         "{} wall contacts) and no least-squares step reduces it",
                                         residual_of(sys), sys.free_coordinates.size(), sys.contacts)
                           : fmt::format("stalled at {}: no step reduces it (a local minimum of the "
                                         "residual, not an equilibrium)", residual_text(sys))))
          break;
        continue;
      }
    }
    merit_history.push_back(merit(st));
    const size_t window = static_cast<size_t>(options.stall_window);
    const bool stagnant = merit_history.size() > window &&
                          merit_history.back() > options.stall_ratio * merit_history[merit_history.size() - 1 - window];
    accept();
    if (stagnant && stall(fmt::format("stalled at {}: {} iterations reduced it by less than {:.2g} %",
                                      residual_text(sys), options.stall_window, 100 * (1 - options.stall_ratio))))
      break;
  }

  // Results (e and sys belong to s).
  result.iterations = iteration;
  summary.newton_steps = iteration - summary.pseudo_time_steps;
  result.summary = std::move(summary);
  result.residual = residual_of(sys);
  result.joint_angles = s.q;
  result.tensions = e.tensions;
  result.length_changes = e.terms.delta_L;
  result.stretches = e.tensions.cwiseProduct(e.compliance);
  result.displacements = result.stretches - e.terms.delta_L;
  result.contact_moments = VectorX::Zero(nq);
  result.at_limit.assign(nq, false);
  for (int c = 0; c < nq; ++c) {
    // On a limit to rounding: a coordinate held there by a section sum lands within an ulp of it.
    const auto& j = model.joints()[joint_of[c]];
    constexpr double kOnLimit = 1e-12;
    if (s.q[c] < j.upper - kOnLimit && s.q[c] > j.lower + kOnLimit) continue;
    result.joint_angles[c] = s.q[c] >= j.upper - kOnLimit ? j.upper : j.lower;
    result.at_limit[c] = true;
    result.contact_moments[c] = -e.Q[c];
  }
  result.X_WT = e.terms.kinematics.X_WT;
  for (const auto& contact : e.terms.wall_contacts) result.wall_forces.push_back({contact.disk, contact.force});
  result.wall_multipliers = s.lambda;
  for (int i = 0; i < e.gaps.size(); ++i) {
    const WallCandidate c = wall_candidate(model, i);
    if (e.gaps[i] < result.min_wall_gap) {
      result.min_wall_gap = e.gaps[i];
      result.min_wall_gap_disk = c.disk;
      result.min_wall_gap_wall = c.wall;
    }
  }
  for (size_t a = 0; a < e.contacts.size(); ++a) {
    const int i = e.contacts[a];
    const WallCandidate c = wall_candidate(model, i);
    Vector6 W;
    disk_gap(p.load.walls[c.wall], disk_radius(model, c.disk), disk_half_thickness(model, c.disk),
             e.terms.kinematics.X_WD[c.disk], &W);
    const Vector3 force_W = s.lambda[i] * W.head<3>();
    result.wall_contacts.push_back({c.wall, p.load.walls[c.wall].name, c.disk, s.lambda[i], e.gaps[i], force_W});
    result.wall_forces.push_back({c.disk, force_W});
  }
  for (int k = 0; k < m; ++k)
    if (e.slack[k]) result.slack_cables.push_back(model.cables()[k].name);

  if (!converged) {
    result.status = failure.empty() ? Status::MaxIterations : failure_status;
    result.message = failure.empty() ? fmt::format("no equilibrium within {} iterations", options.max_iterations) : failure;
    if (!past_limit.empty() && result.message.find("beyond its interlock") == std::string::npos)
      result.message = past_limit + "; the steps after it: " + result.message;
    return result;
  }
  result.status = Status::Converged;
  if (options.stability != StabilityCheck::None) linearize(s, e, sys);
  if (options.sum_sensitivity && p.mode == Mode::Inverse) {
    linearize(s, e, sys);
    result.sum_sensitivity = sum_sensitivity(sys, nq, static_cast<int>(p.rows.size()), b.reduced);
  }
  if (p.mode == Mode::Tension) {
    check_stability(options, s, e.dQ_dq, "tension", result);
  } else if (options.stability != StabilityCheck::None) {
    check_stability(options, s, displacement_control_jacobian(p, e), "displacement", result);
  } else {
    result.control_mode = "displacement";
  }
  // Loads against the cables' ratings.
  std::vector<std::string> over;
  for (int k = 0; k < m; ++k) {
    const auto& c = model.cables()[k];
    if (e.tensions[k] > c.rated_load)
      over.push_back(fmt::format("{} (section {}) needs {:.1f} N, rated {:.1f} N", c.name, c.section + 1, e.tensions[k], c.rated_load));
  }
  if (!over.empty()) {
    result.status = p.mode == Mode::Inverse ? Status::Infeasible : Status::RatedLoadExceeded;
    result.message = "beyond the rated load: " + cable_list(over);
  }
  if (p.mode == Mode::Displacement && !result.slack_cables.empty())
    result.message += (result.message.empty() ? "" : "; ") + std::string("slack: ") + cable_list(result.slack_cables);
  for (int sec = 0; sec < model.section_count(); ++sec) {
    if (!frozen[sec]) continue;
    int low = -1;
    for (int k : p.section_cables[sec])
      if (s.driver[k] && s.tensions[k] < model.cables()[k].pretension && (low < 0 || s.tensions[k] < s.tensions[low])) low = k;
    if (low < 0) continue;
    const auto& c = model.cables()[low];
    result.message += (result.message.empty() ? "" : "; ") +
                      fmt::format("cable {} (section {}) at {:.2f} N, {:.2f} N below its pretension {:.1f} N: no choice "
                                  "of spare cables holds every cable at its pretension",
                                  c.name, sec + 1, s.tensions[low], c.pretension - s.tensions[low], c.pretension);
  }
  return result;
}

std::vector<Limit> limits_at(const model::RobotModel& model, const VectorX& q) {
  std::vector<Limit> limit(model.coordinate_count(), Limit::Free);
  for (const auto& j : model.joints())
    for (int k = 0; k < j.dof; ++k) {
      const double v = q[j.coordinate + k];
      if (v >= j.upper) limit[j.coordinate + k] = Limit::Upper;
      if (v <= j.lower) limit[j.coordinate + k] = Limit::Lower;
    }
  return limit;
}

void check_start(const model::RobotModel& model, const VectorX& q_start) {
  if (q_start.size() != model.coordinate_count())
    throw InvalidArgument(fmt::format("start has {} joint coordinates, the robot has {}", q_start.size(), model.coordinate_count()));
  kinematics::check_joint_limits(model, q_start);
}

// Direction in the section's plane in which a cable pulls it: +y lever for 1-DoF sections,
// the hole's phase for 2-DoF ones.
double cable_alignment(const model::RobotModel& model, int cable, const kinematics::SectionBend& bend, int dof) {
  const auto& hole = model.cables()[cable].pieces.back().hole_xy;
  if (dof == 1) return bend.theta >= 0 ? hole.y() : -hole.y();
  return hole.x() * std::cos(bend.phi) + hole.y() * std::sin(bend.phi);
}

}  // namespace

std::vector<FrictionDirection> uniform_directions(const model::RobotModel& model, FrictionDirection direction) {
  return std::vector<FrictionDirection>(model.cable_count(), direction);
}

namespace {

StaticsResult solve_inverse_once(const model::RobotModel& model, const kinematics::SectionConfiguration& configuration,
                                 const Load& load, const std::vector<FrictionDirection>& directions,
                                 const Options& options, const StaticsResult* warm_start, Workspace* workspace,
                                 bool pseudo_time = false) {
  const VectorX q_even = kinematics::joints_from_sections(model, configuration);
  Problem p{Mode::Inverse, model, load, directions, direction_mask(directions), {}, {}, {}};
  p.pseudo_time = pseudo_time;
  validate_directions(model, directions);
  p.section_cables.resize(model.section_count());
  for (int k = 0; k < model.cable_count(); ++k) p.section_cables[model.cables()[k].section].push_back(k);
  // Section-sum rows: 1-DoF sections one (towards y); 2-DoF sections two (towards x, towards y).
  for (int sec = 0; sec < model.section_count(); ++sec) {
    const auto& section = model.sections()[sec];
    const auto sums = kinematics::section_sums(model, q_even, sec);
    ConstraintRow towards_x{sec, {}, sums.towards_x}, towards_y{sec, {}, sums.towards_y};
    for (int jj = section.first_joint; jj < section.first_joint + section.joint_count; ++jj) {
      const auto& j = model.joints()[jj];
      if (j.axis == model::JointAxis::X) towards_y.coordinates.push_back(j.coordinate);
      if (j.axis == model::JointAxis::Y) towards_x.coordinates.push_back(j.coordinate);
      if (j.axis == model::JointAxis::XY) {
        towards_x.coordinates.push_back(j.coordinate);
        towards_y.coordinates.push_back(j.coordinate + 1);
      }
    }
    if (!towards_x.coordinates.empty()) p.rows.push_back(towards_x);
    if (!towards_y.coordinates.empty()) p.rows.push_back(towards_y);
    const int cables_here = static_cast<int>(p.section_cables[sec].size());
    if (cables_here < section.dof)
      throw InvalidArgument(fmt::format("section {} has {} DoF but only {} cables anchored there: it cannot be held",
                                        sec + 1, section.dof, cables_here));
  }
  State s;
  s.q = warm_start ? warm_start->joint_angles : q_even;
  if (warm_start) check_start(model, s.q);
  if (warm_start) s.lambda = warm_start->wall_multipliers;
  s.tensions.resize(model.cable_count());
  s.driver.assign(model.cable_count(), false);
  for (int k = 0; k < model.cable_count(); ++k) s.tensions[k] = model.cables()[k].pretension;
  for (int sec = 0; sec < model.section_count(); ++sec) {
    auto cables = p.section_cables[sec];
    const int dof = model.sections()[sec].dof;
    // Drivers: the cables that pull most towards the commanded bend (cold), or the most tensioned (warm).
    std::sort(cables.begin(), cables.end(), [&](int a, int b) {
      if (warm_start && warm_start->tensions.size() == model.cable_count()) {
        const double ta = warm_start->tensions[a] - model.cables()[a].pretension;
        const double tb = warm_start->tensions[b] - model.cables()[b].pretension;
        if (ta != tb) return ta > tb;
      }
      return cable_alignment(model, a, configuration[sec], dof) > cable_alignment(model, b, configuration[sec], dof);
    });
    for (int i = 0; i < dof; ++i) {
      s.driver[cables[i]] = true;
      s.tensions[cables[i]] = warm_start && warm_start->tensions.size() == model.cable_count()
                                  ? std::max(warm_start->tensions[cables[i]], model.cables()[cables[i]].pretension)
                                  : model.cables()[cables[i]].pretension + 1.0;
    }
  }
  s.limit = limits_at(model, s.q);
  StaticsResult r = solve(p, s, options, workspace);
  r.summary.warm_start = warm_start != nullptr;
  return r;
}

// The configuration a fraction λ of the way from `from` to `to`: θ of a 1-DoF section, and the
// bending sums θ·cos φ, θ·sin φ of a 2-DoF one, in proportion.
kinematics::SectionConfiguration blended(const model::RobotModel& model, const kinematics::SectionConfiguration& from,
                                         const kinematics::SectionConfiguration& to, double lambda) {
  auto out = to;
  for (size_t i = 0; i < out.size(); ++i) {
    if (model.sections()[i].dof == 1) {
      out[i].theta = (1 - lambda) * from[i].theta + lambda * to[i].theta;
      continue;
    }
    const double x = (1 - lambda) * from[i].theta * std::cos(from[i].phi) + lambda * to[i].theta * std::cos(to[i].phi);
    const double y = (1 - lambda) * from[i].theta * std::sin(from[i].phi) + lambda * to[i].theta * std::sin(to[i].phi);
    out[i].theta = std::hypot(x, y);
    out[i].phi = out[i].theta > 0 ? std::atan2(y, x) : to[i].phi;
  }
  return out;
}
// The load a fraction λ of the way from none to the target.

Load scaled(const Load& load, double lambda) {
  Load out = load;
  out.payload_mass *= lambda;
  out.tool_force_W *= lambda;
  out.tool_moment_W *= lambda;
  return out;
}

// Continuation after a failed solve: step(λ, previous) for λ = 1/n, 2/n, … 1, each warm-started
// from the step before, with n = 4, 8, 16 until every step converges (the last may also end
// infeasible: beyond the rated loads is an answer). Returns the failed result if none does.
// A result reached after `failed`: its attempts and solves count in the answer's summary.
void record_fallback(StaticsResult& next, const StaticsResult& failed) {
  auto attempts = failed.summary.attempts;
  if (failed.status != Status::Converged) attempts.push_back(failed.brief_report());
  attempts.insert(attempts.end(), next.summary.attempts.begin(), next.summary.attempts.end());
  next.summary.attempts = std::move(attempts);
  next.summary.solves += failed.summary.solves;
  next.summary.warm_start = failed.summary.warm_start;
}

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
model::RobotModel with_friction_scaled(const model::RobotModel& model, double lambda) {
  model::RobotDescription description = model.description();
  for (double& c : description.friction.coefficients) c *= lambda;
  return model::RobotModel::compile(description);
}

bool has_friction(const model::RobotModel& model) {
  const auto& c = model.friction().coefficients;
  return c[0] != 0.0 || c[1] != 0.0 || c[2] != 0.0;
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

}  // namespace

StaticsResult solve_inverse(const model::RobotModel& model, const kinematics::SectionConfiguration& configuration,
                            const Load& load, const std::vector<FrictionDirection>& directions, const Options& options,
                            const StaticsResult* warm_start, Workspace* workspace) {
  StaticsResult r = solve_inverse_once(model, configuration, load, directions, options, warm_start, workspace);
  auto stalled = [&](const StaticsResult& result) {
    return options.fallbacks &&
           (result.status == Status::MaxIterations || result.status == Status::Singular || result.status == Status::Stalled);
  };
  // Friction's kinks at straight passes (Options::friction_continuation): the same start without
  // friction, then friction raised in steps.
  if (stalled(r) && options.friction_continuation && has_friction(model)) {
    r = continue_friction(model, std::move(r), options, warm_start,
                          [&](const model::RobotModel& robot, const StaticsResult* start) {
                            return solve_inverse_once(robot, configuration, load, directions, options, start, workspace);
                          });
  }
  // Newton can stall far from the equilibrium (the backbone is weak against the cables and gravity,
  // so the split among a section's joints is ill-conditioned, and a tip section can buckle into a
  // zig-zag). Then start from the even split; then continue from the straight, unloaded arm in
  // steps, each warm-started from the last. (A continuation from the warm start's shape stalls
  // where the warm start did: at the target.)
  if (stalled(r) && warm_start) {
    StaticsResult cold = solve_inverse_once(model, configuration, load, directions, options, nullptr, workspace);
    cold.iterations += r.iterations;
    record_fallback(cold, r);
    cold.summary.cold_restart = true;
    r = std::move(cold);
  }
  if (stalled(r)) {
    const auto straight = kinematics::straight_configuration(model);
    r = continue_in_steps(std::move(r), options, [&](double lambda, const StaticsResult* previous) {
      return solve_inverse_once(model, blended(model, straight, configuration, lambda), scaled(load, lambda),
                                directions, options, previous, workspace);
    });
  }
  if (stalled(r) && options.pseudo_time_steps > 0) {
    // Last resort: pseudo-time steps from the warm start (or the even split).
    StaticsResult pt = solve_inverse_once(model, configuration, load, directions, options, warm_start, workspace, true);
    pt.iterations += r.iterations;
    record_fallback(pt, r);
    r = std::move(pt);
  }
  if (r.status != Status::Converged) {
    // Name the section whose cables ran out: the cable furthest beyond its rated load.
    int worst = -1;
    double worst_ratio = 1.0;
    for (int k = 0; k < model.cable_count(); ++k) {
      const double ratio = r.tensions[k] / model.cables()[k].rated_load;
      if (ratio > worst_ratio) {
        worst_ratio = ratio;
        worst = k;
      }
    }
    if (worst >= 0) {
      const auto& c = model.cables()[worst];
      if (r.status == Status::Infeasible) {
        // An equilibrium that needs more than a rating (or no spare set): proven, say where.
        r.message = fmt::format("section {} cannot be held: cable {} would need {:.1f} N, above its rated load {:.1f} N ({})",
                                c.section + 1, c.name, r.tensions[worst], c.rated_load, r.message);
      } else {
        // A solve that stopped short of an equilibrium proves nothing about the tensions its last
        // iterate had: it stays a failure, and says what it saw.
        r.message += fmt::format("; its last iterate had cable {} (section {}) at {:.1f} N, above its rated load "
                                 "{:.1f} N, but at no equilibrium",
                                 c.name, c.section + 1, r.tensions[worst], c.rated_load);
      }
    }
  }
  return r;
}

StaticsResult solve_forward_tension(const model::RobotModel& model, const VectorX& tensions, const Load& load,
                                    const std::vector<FrictionDirection>& directions, const VectorX& q_start,
                                    const Options& options, Workspace* workspace) {
  if (tensions.size() != model.cable_count())
    throw InvalidArgument(fmt::format("expected {} tensions, got {}", model.cable_count(), tensions.size()));
  for (int k = 0; k < tensions.size(); ++k)
    if (!std::isfinite(tensions[k]) || tensions[k] < 0)
      throw InvalidArgument(fmt::format("tension of cable {} must be zero or positive, got {} N", model.cables()[k].name, tensions[k]));
  check_start(model, q_start);
  auto once_on = [&](const model::RobotModel& robot, const VectorX& T, const Load& l, const VectorX& start,
                     bool pseudo_time = false) {
    Problem p{Mode::Tension, robot, l, directions, direction_mask(directions), T, {}, {}};
    p.pseudo_time = pseudo_time;
    const State s{start, T, limits_at(robot, start), {}, {}};
    StaticsResult r = solve(p, s, options, workspace);
    if (r.is_converged()) return r;
    // A start far from the equilibrium (a load added to a held shape folds it onto its
    // interlocks): the min-map's guess from the start's residual.
    p.keep_start_set = false;
    StaticsResult again = solve(p, s, options, workspace);
    again.iterations += r.iterations;
    record_fallback(again, r);
    again.summary.min_map_restart = true;
    return again;
  };
  auto once = [&](const VectorX& T, const Load& l, const VectorX& start, bool pseudo_time = false) {
    return once_on(model, T, l, start, pseudo_time);
  };
  StaticsResult r = once(tensions, load, q_start);
  if (!options.fallbacks) return r;
  // Still no equilibrium (e.g. from straight to the C-c shape, where the body's interlocks are
  // reached in an order Newton cannot follow): continue from every cable at its pretension and no
  // load to the given tensions and load, each step started at the last one's equilibrium. The
  // equilibrium returned is the one this continuation reaches.
  if (!r.is_converged()) {
    VectorX pretension(model.cable_count());
    for (int k = 0; k < model.cable_count(); ++k) pretension[k] = std::min(model.cables()[k].pretension, tensions[k]);
    r = continue_in_steps(std::move(r), options, [&](double lambda, const StaticsResult* previous) {
      return once((1 - lambda) * pretension + lambda * tensions, scaled(load, lambda),
                  previous ? previous->joint_angles : q_start);
    });
  }
  // After the tension continuation (from straight to C-c it converges where the friction
  // continuation first would cost 250 iterations instead of 109).
  if (!r.is_converged() && r.status != Status::Infeasible && options.friction_continuation && has_friction(model)) {
    r = continue_friction(model, std::move(r), options, nullptr,
                          [&](const model::RobotModel& robot, const StaticsResult* start) {
                            return once_on(robot, tensions, load, start ? start->joint_angles : q_start);
                          });
  }
  if (!r.is_converged() && r.status != Status::Infeasible && options.pseudo_time_steps > 0) {
    StaticsResult pt = once(tensions, load, q_start, true);  // last resort: pseudo-time steps
    pt.iterations += r.iterations;
    record_fallback(pt, r);
    r = std::move(pt);
  }
  return r;
}

namespace {

// The tension each cable's stretch gives at q for displacements u: max(0, (u + ΔL(q))/c(q)).
VectorX spring_tensions(const model::RobotModel& model, const VectorX& u, const Load& load,
                        const std::vector<FrictionDirection>& directions, const VectorX& q) {
  ConfigurationTerms terms;
  evaluate_terms(model, q, load, direction_mask(directions), false, terms);
  VectorX T(model.cable_count());
  for (int k = 0; k < model.cable_count(); ++k)
    T[k] = std::max(0.0, (u[k] + terms.delta_L[k]) / stretch_compliance(model, terms, k, directions[k]));
  return T;
}

StaticsResult forward_displacement(const model::RobotModel& model, const VectorX& displacements, const Load& load,
                                   const std::vector<FrictionDirection>& directions, const VectorX& q_start,
                                   const VectorX* tensions_start, const VectorX* lambda_start, const Options& options,
                                   Workspace* workspace, const std::vector<bool>* on_tension = nullptr,
                                   const VectorX* held_tensions = nullptr) {
  if (displacements.size() != model.cable_count())
    throw InvalidArgument(fmt::format("expected {} displacements, got {}", model.cable_count(), displacements.size()));
  for (int k = 0; k < displacements.size(); ++k)
    if (!std::isfinite(displacements[k]))
      throw InvalidArgument(fmt::format("displacement of cable {} is not a finite number", model.cables()[k].name));
  check_start(model, q_start);
  validate_directions(model, directions);
  auto once_on = [&](const model::RobotModel& robot, const VectorX& u, const Load& l, const VectorX& q0,
                     const VectorX* T0, const VectorX* lambda0, const VectorX* held, bool pseudo_time = false) {
    // The min-map's first guess: from straight it leads to the equilibrium the inverse solved
    // for, where the start's set can lead to another one.
    Problem p{Mode::Displacement, robot, l, directions, direction_mask(directions), u, {}, {}, false};
    p.pseudo_time = pseudo_time;
    const bool given = T0 && T0->size() == model.cable_count();
    if (on_tension) {
      p.on_tension = *on_tension;
      p.held_tensions = *held;
    }
    State s{q0, given ? *T0 : spring_tensions(robot, u, l, directions, q0), limits_at(robot, q0), {}, {}};
    if (!given && on_tension)
      for (int k = 0; k < model.cable_count(); ++k)
        if ((*on_tension)[k]) s.tensions[k] = (*held)[k];
    if (lambda0) s.lambda = *lambda0;
    StaticsResult r = solve(p, s, options, workspace);
    r.summary.warm_start = given;
    return r;
  };
  auto once = [&](const VectorX& u, const Load& l, const VectorX& q0, const VectorX* T0, const VectorX* lambda0,
                  const VectorX* held, bool pseudo_time = false) {
    return once_on(model, u, l, q0, T0, lambda0, held, pseudo_time);
  };
  StaticsResult r = once(displacements, load, q_start, tensions_start, lambda_start, held_tensions);
  if (!options.fallbacks) return r;
  if (!r.is_converged() && !tensions_start) {
    // From the kinematic shape of the displacements instead (the even split whose cable length
    // changes are nearest −u): the cables are stiff, so the equilibrium lies near it, where from
    // straight a displacement of millimetres means tensions of kilonewtons at the first iterate.
    VectorX weights = VectorX::Ones(model.cable_count());
    if (on_tension)
      for (int k = 0; k < model.cable_count(); ++k) weights[k] = (*on_tension)[k] ? 0.0 : 1.0;
    const VectorX q_kinematic = kinematics::even_split_nearest_length_changes(model, -displacements, weights);
    StaticsResult kinematic = once(displacements, load, q_kinematic, nullptr, nullptr, held_tensions);
    if (kinematic.is_converged()) {
      kinematic.iterations += r.iterations;
      record_fallback(kinematic, r);
      kinematic.summary.kinematic_start = true;
      return kinematic;
    }
  }
  // Far from the start Newton can stall; then continue the displacements and the load from a
  // fraction of the way in steps, each warm-started from the last (the equilibrium reached is the
  // one this continuation from the start leads to).
  if (!r.is_converged()) {
    r = continue_in_steps(std::move(r), options, [&](double lambda, const StaticsResult* previous) {
      // A cable held on tension goes there from its pretension.
      VectorX held;
      if (held_tensions) {
        held = *held_tensions;
        for (int k = 0; k < model.cable_count(); ++k)
          held[k] = (1 - lambda) * std::min(model.cables()[k].pretension, held[k]) + lambda * held[k];
      }
      return once(lambda * displacements, scaled(load, lambda), previous ? previous->joint_angles : q_start,
                  previous ? &previous->tensions : nullptr, previous ? &previous->wall_multipliers : nullptr,
                  held_tensions ? &held : nullptr);
    });
  }
  // After the displacement continuation, as in the tension solve.
  if (!r.is_converged() && options.friction_continuation && has_friction(model)) {
    r = continue_friction(model, std::move(r), options, nullptr,
                          [&](const model::RobotModel& robot, const StaticsResult* start) {
                            return start ? once_on(robot, displacements, load, start->joint_angles, &start->tensions,
                                                   &start->wall_multipliers, held_tensions)
                                         : once_on(robot, displacements, load, q_start, tensions_start, lambda_start,
                                                   held_tensions);
                          });
  }
  if (!r.is_converged() && options.pseudo_time_steps > 0) {
    // Last resort: pseudo-time steps from the start.
    StaticsResult pt = once(displacements, load, q_start, tensions_start, lambda_start, held_tensions, true);
    pt.iterations += r.iterations;
    record_fallback(pt, r);
    r = std::move(pt);
  }
  return r;
}

}  // namespace

StaticsResult solve_forward_displacement(const model::RobotModel& model, const VectorX& displacements,
                                         const Load& load, const std::vector<FrictionDirection>& directions,
                                         const VectorX& q_start, const Options& options, Workspace* workspace) {
  return forward_displacement(model, displacements, load, directions, q_start, nullptr, nullptr, options, workspace);
}

namespace {

StaticsResult forward_hold(const model::RobotModel& model, const MixedHold& hold, const Load& load,
                           const std::vector<FrictionDirection>& directions, const VectorX& q_start,
                           const StaticsResult* start, const Options& options, Workspace* workspace) {
  const int m = model.cable_count();
  if (static_cast<int>(hold.cables.size()) != m)
    throw InvalidArgument(fmt::format("hold: expected a hold for each of the {} cables, got {}", m, hold.cables.size()));
  std::vector<bool> on_tension(m);
  bool any_displacement = false;
  for (int k = 0; k < m; ++k) {
    on_tension[k] = hold.cables[k] == CableHold::Tension;
    any_displacement |= !on_tension[k];
  }
  VectorX u = VectorX::Zero(m), T = VectorX::Zero(m);
  for (int k = 0; k < m; ++k) {
    const auto& cable = model.cables()[k];
    if (on_tension[k]) {
      if (hold.tensions.size() != m)
        throw InvalidArgument(fmt::format("hold: cable {} is held on tension, but {} tensions were given for {} cables",
                                          cable.name, hold.tensions.size(), m));
      T[k] = hold.tensions[k];
      if (!std::isfinite(T[k]) || T[k] < 0)
        throw InvalidArgument(fmt::format("tension of cable {} must be zero or positive, got {} N", cable.name, T[k]));
      if (T[k] > cable.rated_load)
        throw InvalidArgument(fmt::format("tension of cable {} is {} N, above its rated load {} N", cable.name, T[k],
                                          cable.rated_load));
    } else {
      if (hold.displacements.size() != m)
        throw InvalidArgument(fmt::format("hold: cable {} is held on displacement, but {} displacements were given for {} cables",
                                          cable.name, hold.displacements.size(), m));
      u[k] = hold.displacements[k];
    }
  }
  if (!any_displacement) {
    const VectorX& q0 = start ? start->joint_angles : q_start;
    return solve_forward_tension(model, T, load, directions, q0, options, workspace);
  }
  StaticsResult r = start ? forward_displacement(model, u, load, directions, start->joint_angles, &start->tensions,
                                                 &start->wall_multipliers, options, workspace, &on_tension, &T)
                          : forward_displacement(model, u, load, directions, q_start, nullptr, nullptr, options, workspace,
                                                 &on_tension, &T);
  if (std::find(on_tension.begin(), on_tension.end(), true) != on_tension.end()) r.control_mode = "mixed";
  return r;
}

}  // namespace

StaticsResult solve_forward(const model::RobotModel& model, const MixedHold& hold, const Load& load,
                            const std::vector<FrictionDirection>& directions, const VectorX& q_start,
                            const Options& options, Workspace* workspace) {
  return forward_hold(model, hold, load, directions, q_start, nullptr, options, workspace);
}

StaticsResult solve_forward(const model::RobotModel& model, const MixedHold& hold, const Load& load,
                            const std::vector<FrictionDirection>& directions, const StaticsResult& start,
                            const Options& options, Workspace* workspace) {
  return forward_hold(model, hold, load, directions, start.joint_angles, &start, options, workspace);
}

StaticsResult solve_forward_displacement(const model::RobotModel& model, const VectorX& displacements,
                                         const Load& load, const std::vector<FrictionDirection>& directions,
                                         const StaticsResult& start, const Options& options, Workspace* workspace) {
  return forward_displacement(model, displacements, load, directions, start.joint_angles, &start.tensions,
                              &start.wall_multipliers, options, workspace);
}

}  // namespace slender::statics
