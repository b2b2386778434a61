// The Newton system of one solve on its active set: values and derivatives at a state, the
// residual and its Jacobian, the active set (min-map), the reduced system and its steps
// (docs/statics.md, "The engine").
#include "statics/detail/engine.hpp"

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

namespace slender::statics::detail {

namespace {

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

}  // namespace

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
  const model::Joint& j = model.joints()[joint_of[c]];
  return j.lower_of(c - j.coordinate);
}

double upper_of(const model::RobotModel& model, const std::vector<int>& joint_of, int c) {
  const model::Joint& j = model.joints()[joint_of[c]];
  return j.upper_of(c - j.coordinate);
}

void evaluate_springs(const Problem& p, Evaluation& e) {
  const int m = p.model.cable_count();
  e.slack.assign(m, false);
  if (p.mode != Mode::Displacement) return;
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

// Values at the state: tensions in force, Q. Enough for the active set and the merit.
void evaluate_values(const Problem& p, const State& s, Evaluation& e) {
  const auto& model = p.model;
  const int m = model.cable_count();
  evaluate_terms(model, s.q, p.load, p.mask, false, e.terms);
  e.compliance.resize(m);
  for (int k = 0; k < m; ++k) e.compliance[k] = stretch_compliance(model, e.terms, k, p.directions[k]);
  evaluate_springs(p, e);
  if (p.mode == Mode::Hold) {
    evaluate_hold_values(p, s.q, e);
  } else {
    e.tensions = p.mode == Mode::Tension ? p.given : s.tensions;
    e.Q = e.terms.Q_passive;
    add_cable_forces(model, e.terms, e.tensions, p.directions, e.Q);
  }
  if (!p.load.walls.empty()) evaluate_wall_gaps(model, p.load, e.terms, e.gaps);
  evaluate_land(p, e);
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
  if (p.mode == Mode::Hold) {
    add_hold_jacobian(p, e);
  } else {
    add_cable_force_jacobian(model, e.terms, e.tensions, p.directions, e.dQ_dq);
    cable_force_tension_jacobian(model, e.terms, p.directions, e.dQ_dT);
  }
  if (!e.contacts.empty()) {
    // The contacts' forces λ·∂g/∂q change with q through the rims' poses and the arm's motion.
    VectorX gradient(nq);
    Vector6 W;
    Matrix6 H;
    for (int i : e.contacts) {
      wall_gap_gradient(model, p.load, e.terms, i, gradient, &W, &H);
      add_wall_hessian(model, p.load, s.q, e.terms, i, s.lambda[i], W, H, e.dQ_dq);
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
    if (s.limit[c] == Limit::Free) {
      sys.free_coordinates.push_back(c);
      sys.F[c] = e.Q[c];
    } else {
      sys.F[c] = kContactScale * (s.q[c] - held_value(model, joint_of, c, s.limit[c]));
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
  for (int i = from; i < to; ++i) {
    // A NaN row is no row met: std::max would pass it over and read it as converged.
    if (std::isnan(v[i])) return std::numeric_limits<double>::infinity();
    m = std::max(m, std::abs(v[i]));
  }
  return m;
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

void update_active_set(const Problem& p, const std::vector<int>& joint_of, State& s, const VectorX& Q,
                       const VectorX& land_capacity) {
  const auto& model = p.model;
  if (s.land_side.empty() && has_land(model)) s.land_side.assign(model.coordinate_count(), 0);
  for (int c = 0; c < model.coordinate_count(); ++c) {
    const auto& j = model.joints()[joint_of[c]];
    double z = s.q[c] + Q[c] / kContactScale;
    const int k = c - j.coordinate;
    if (j.has_land()) {
      // The land's soft threshold before the interlocks' projection (the proximal map of the
      // land's C·w/2·|θ| and the limits' indicator, in that order for a 1-DoF joint): within its
      // capacity the joint rests on the land; beyond, it turns with the land resisting.
      const double capacity = land_capacity[c];
      if (std::abs(z) <= capacity / kContactScale) {
        s.limit[c] = Limit::Land;
        s.land_side[c] = 0;
        continue;
      }
      s.land_side[c] = z > 0 ? 1 : -1;
      z -= s.land_side[c] * capacity / kContactScale;
    }
    s.limit[c] = z >= j.upper_of(k) ? Limit::Upper : z <= j.lower_of(k) ? Limit::Lower : Limit::Free;
  }
  free_least_pressing(p, joint_of, s, Q, land_capacity);
}

// The inverse's rule for a section-sum row whose coordinates all rest on limits: the one pressing
// least stays free, among those the sum can hold within their limits. Freed, a coordinate takes
// what the sum leaves it, target − Σ the others' limits; one that would be put beyond its own limit
// so cannot be the free one (the sum would hold it there, past its interlock, and the min-map lock
// it again: a loop that used to end in "the equilibrium found puts … beyond its interlock" — a
// section of asymmetric interlocks, four joints on each, its sum 0.02° inside the extreme).
void free_least_pressing(const Problem& p, const std::vector<int>& joint_of, State& s, const VectorX& Q,
                         const VectorX& land_capacity) {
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
      locked_sum += held_value(model, joint_of, c, s.limit[c]);
    }
    if (!all_locked) continue;
    int least = -1, least_admissible = -1;
    double least_pressure = std::numeric_limits<double>::infinity(), least_admissible_pressure = least_pressure;
    for (int c : row.coordinates) {
      const auto& j = model.joints()[joint_of[c]];
      const double z = s.q[c] + Q[c] / kContactScale;
      // On a land, how far within its capacity; on an interlock, how far beyond it (the land's
      // moment, where it has one, taken off first).
      const double capacity = j.has_land() ? land_capacity[c] / kContactScale : 0.0;
      const double side = s.land_side.empty() ? 0.0 : s.land_side[c];
      const double pressure = s.limit[c] == Limit::Land    ? capacity - std::abs(z)
                              : s.limit[c] == Limit::Upper ? z - side * capacity - j.upper_of(c - j.coordinate)
                                                           : j.lower_of(c - j.coordinate) - (z - side * capacity);
      const double at = held_value(model, joint_of, c, s.limit[c]);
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
    if (least < 0) continue;
    // A joint freed from its land turns the way the others push it, its land resisting.
    if (s.limit[least] == Limit::Land) s.land_side[least] = s.q[least] + Q[least] / kContactScale > 0 ? 1 : -1;
    s.limit[least] = Limit::Free;
  }
}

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

}  // namespace slender::statics::detail
