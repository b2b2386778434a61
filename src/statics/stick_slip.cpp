// Friction that can stick: each cable's holes at fixed joint angles, solved per cable, and the
// hold's tensions eliminated from the engine's joint equilibrium (stick_slip.hpp, docs/statics.md).
#include "slender/statics/stick_slip.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/kinematics/cable_kinematics.hpp"
#include "slender/kinematics/forward_kinematics.hpp"
#include "slender/statics/friction.hpp"
#include "slender/statics/generalized_forces.hpp"
#include "statics/detail/engine.hpp"

namespace slender::statics {

namespace detail {

namespace {

// A hole's equations are solved to this [N]: far below what the joint equilibrium can see (a
// tension off by 1e-10 N moves a joint's balance by 1e-12 N·m on a 6 mm lever), above round-off
// (EA·(1 − M/L) with M/L to 1e-16 is 1e-11 N).
constexpr double kHoleTolerance = 1e-10;
constexpr int kHoleIterations = 60;
constexpr int kHoleHalvings = 30;
// The slope a slack piece's law gets in the holes' Jacobian, as a fraction of its taut one.
constexpr double kSlackSlope = 1e-6;

// The generalized force every coordinate gets where a cable's holes could not be solved: a
// residual no step accepts and no solve calls converged [N·m].
constexpr double kUnsolvedResidual = 1e30;
// A hold's Newton steps (solve_hold).
constexpr double kHoldMaxStep = 0.01;  // [rad]
constexpr int kHoldStallWindow = 30;

int index_of(FrictionDirection d) { return static_cast<int>(d); }

double material_of_pieces(const VectorX& rest) { return rest.sum() - rest[0]; }

}  // namespace

void Tridiagonal::resize(int n) {
  lower.setZero(n);
  diag.setZero(n);
  upper.setZero(n);
  factor_upper.setZero(n);
  inverse_pivot.setZero(n);
}

bool Tridiagonal::factor() {
  const int n = static_cast<int>(diag.size());
  double scale = 0.0;
  for (int i = 0; i < n; ++i) scale = std::max(scale, std::abs(diag[i]));
  for (int i = 0; i < n; ++i) {
    const double m = diag[i] - (i > 0 ? lower[i] * factor_upper[i - 1] : 0.0);
    if (!(std::abs(m) > 1e-14 * scale) || !std::isfinite(m)) return false;
    // Its reciprocal: the solves multiply (a division in each row of the serial sweeps costs
    // several times a product, and the eliminated Jacobian makes one solve per coordinate).
    inverse_pivot[i] = 1.0 / m;
    factor_upper[i] = i + 1 < n ? upper[i] * inverse_pivot[i] : 0.0;
  }
  return true;
}

void Tridiagonal::solve(Eigen::Ref<VectorX> rhs) const {
  const int n = static_cast<int>(diag.size());
  for (int i = 0; i < n; ++i) rhs[i] = (rhs[i] - (i > 0 ? lower[i] * rhs[i - 1] : 0.0)) * inverse_pivot[i];
  for (int i = n - 2; i >= 0; --i) rhs[i] -= factor_upper[i] * rhs[i + 1];
}

void Tridiagonal::solve_local(Eigen::Ref<VectorX> rhs, int first, int& lo, int& hi) const {
  const int n = static_cast<int>(diag.size());
  // Forward: rows before `first` stay zero; past first + 1 the sweep carries a value only while
  // each row couples to the one before.
  hi = first;
  for (int i = first; i < n; ++i) {
    if (i > first + 1 && lower[i] == 0.0) break;
    rhs[i] = (rhs[i] - (i > first ? lower[i] * rhs[i - 1] : 0.0)) * inverse_pivot[i];
    hi = i + 1;
  }
  // Back: a row whose factor_upper is zero (upper = 0) takes nothing from the row after it.
  lo = first;
  for (int i = hi - 2; i >= 0; --i) {
    if (i < first && factor_upper[i] == 0.0) break;
    rhs[i] -= factor_upper[i] * rhs[i + 1];
    lo = std::min(lo, i);
  }
}

double cable_material(const model::Cable& cable, double displacement) {
  double rest = cable.outside_length;
  for (const auto& piece : cable.pieces) rest += piece.rest_length;
  return rest - displacement;
}

void rest_lengths_after(const VectorX& rest, double material, const VectorX& s, VectorX& out) {
  const int n = static_cast<int>(s.size());
  out.resize(n + 1);
  for (int g = 0; g < n; ++g) out[g + 1] = rest[g + 1] + s[g] - (g + 1 < n ? s[g + 1] : 0.0);
  out[0] = material - material_of_pieces(rest) - s[0];
}

void evaluate_cable_slips(const CableGeometry& g, const VectorX& rest, double material, const VectorX& s,
                          CableSlips& out) {
  const int n = static_cast<int>(s.size());
  const double EA = g.axial_stiffness;
  out.tensions.resize(n + 1);
  out.dT_dM.resize(n + 1);
  out.dT_dL.resize(n + 1);
  out.residual.resize(n);
  out.branch.resize(n);
  out.limit_gradient.resize(n);
  out.jacobian.resize(n);
  // One-sided law of each piece: T = max(0, EA·(1 − M/L)).
  out.jacobian_dT_dM.resize(n + 1);
  auto set_piece = [&](int i, double M, double L) {
    const double T = EA * (1.0 - M / L);
    const bool taut = T > 0.0;
    out.tensions[i] = taut ? T : 0.0;
    out.dT_dM[i] = taut ? -EA / L : 0.0;
    out.dT_dL[i] = taut ? EA * M / (L * L) : 0.0;
    // A taut stretch between two slack pieces, its holes slipping, could slide as a whole: the
    // slack law's zero slope makes the Jacobian singular there. A faint slope keeps Newton's
    // direction defined; the residual, and so the solution, keep the exact law.
    out.jacobian_dT_dM[i] = taut ? out.dT_dM[i] : -kSlackSlope * EA / L;
  };
  set_piece(0, material - material_of_pieces(rest) - s[0], g.outside_length);
  for (int p = 0; p < n; ++p) set_piece(p + 1, rest[p + 1] + s[p] - (p + 1 < n ? s[p + 1] : 0.0), g.lengths[p]);
  for (int i = 0; i < n; ++i) {
    const double t_in = out.tensions[i], t_out = out.tensions[i + 1];
    auto& grad = out.limit_gradient[i];
    // μ·|T_out·A − T_in·B|, as hole_friction_limit has it, with its derivatives in the tensions.
    const Eigen::Vector2d normal = t_out * g.lean_out[i] - t_in * g.lean_in[i];
    const double n2 = normal.squaredNorm();
    const double norm = n2 > 1e-300 ? std::sqrt(n2) : 0.0;
    const double cap = g.mu[i] * norm;
    grad.setZero();
    if (norm > 0.0) {
      grad[4] = -g.mu[i] * normal.dot(g.lean_in[i]) / norm;
      grad[5] = g.mu[i] * normal.dot(g.lean_out[i]) / norm;
    }
    const double r = t_out - t_in;
    const double z = r + g.kappa[i] * s[i];
    auto& J = out.jacobian;
    J.lower[i] = J.diag[i] = J.upper[i] = 0.0;
    // Neither side pulls (both pieces slack): nothing moves the cable through the hole.
    const int branch = (t_in == 0.0 && t_out == 0.0) ? 0 : z > cap ? 1 : z < -cap ? -1 : 0;
    out.branch[i] = static_cast<signed char>(branch);
    if (branch == 0) {
      out.residual[i] = -g.kappa[i] * s[i];
      J.diag[i] = -g.kappa[i];
      continue;
    }
    out.residual[i] = r - branch * cap;
    // ∂R/∂T_in and ∂R/∂T_out; T_in = T[i] moves with s_{i−1} (+) and s_i (−), T_out = T[i+1] with
    // s_i (+) and s_{i+1} (−).
    const double dR_in = -1.0 - branch * grad[4], dR_out = 1.0 - branch * grad[5];
    const VectorX& dM = out.jacobian_dT_dM;
    J.diag[i] = -dR_in * dM[i] + dR_out * dM[i + 1];
    if (i > 0) J.lower[i] = dR_in * dM[i];
    if (i + 1 < n) J.upper[i] = -dR_out * dM[i + 1];
  }
}

bool solve_cable_slips(const CableGeometry& g, const VectorX& rest, double material, CableSlips& out) {
  const int n = static_cast<int>(g.lengths.size());
  if (out.slips.size() != n || !out.slips.allFinite()) out.slips.setZero(n);
  out.solved = false;
  evaluate_cable_slips(g, rest, material, out.slips, out);
  double merit = out.residual.squaredNorm();
  for (int iteration = 0; iteration < kHoleIterations; ++iteration) {
    if (out.residual.lpNorm<Eigen::Infinity>() <= kHoleTolerance) {
      // One more full step on the same branches takes the residual to round-off (Newton's
      // convergence is quadratic there): the joint equilibrium's Jacobian by differences sees it.
      if (out.jacobian.factor() && merit > 0.0) {
        out.step = -out.residual;
        out.jacobian.solve(out.step);
        out.trial = out.slips + out.step;
        const VectorX kept = out.slips;
        evaluate_cable_slips(g, rest, material, out.trial, out);
        if (out.residual.squaredNorm() < merit) out.slips = out.trial;
        else evaluate_cable_slips(g, rest, material, kept, out);
      }
      out.solved = out.jacobian.factor();
      return out.solved;
    }
    if (!out.jacobian.factor()) return false;
    out.step = -out.residual;
    out.jacobian.solve(out.step);
    // Halve the step until the holes' residual falls: a hole's branch changes along it (stuck to
    // slipping), where the equations have a kink.
    double a = 1.0;
    bool decreased = false;
    for (int h = 0; h <= kHoleHalvings && !decreased; ++h, a *= 0.5) {
      out.trial = out.slips + a * out.step;
      evaluate_cable_slips(g, rest, material, out.trial, out);
      const double next = out.residual.squaredNorm();
      if (next < merit || next <= kHoleTolerance * kHoleTolerance) {
        out.slips = out.trial;
        merit = next;
        decreased = true;
      }
    }
    if (!decreased) {
      evaluate_cable_slips(g, rest, material, out.slips, out);
      return false;
    }
  }
  return false;
}

// Each stick cable's geometry at the evaluation's joint angles.
void cable_geometry(const model::RobotModel& model, const VectorX& q, const ConfigurationTerms& terms, int k,
                  CableGeometry& g) {
  const model::Cable& cable = model.cables()[k];
  const int n = static_cast<int>(cable.pieces.size());
  g.friction = &model.friction();
  g.axial_stiffness = cable.axial_stiffness;
  g.outside_length = cable.outside_length;
  g.lengths.resize(n);
  g.betas.resize(n);
  g.kappa.resize(n);
  for (int p = 0; p < n; ++p) {
    const int j = cable.pieces[p].joint;
    g.lengths[p] = terms.piece_lengths(k, j);
    g.betas[p] = kinematics::bend_vector(model.joints()[j], q);
    g.kappa[p] = cable.axial_stiffness / cable.pieces[p].rest_length;
  }
  g.mu.resize(n);
  g.lean_out.resize(n);
  g.lean_in.resize(n);
  for (int p = 0; p < n; ++p) {
    const Eigen::Vector2d beta_in = p == 0 ? Eigen::Vector2d::Zero() : g.betas[p - 1];
    g.lean_out[p] = piece_lean(g.betas[p]);
    g.lean_in[p] = -piece_lean(beta_in);
    g.mu[p] = model.friction().mu(turn_angle(beta_in, g.betas[p]));
  }
}


void evaluate_hold_values(const Problem& p, const VectorX& q, Evaluation& e) {
  const auto& model = p.model;
  const int m = model.cable_count();
  const HoldProblem& hold = *p.hold;
  HoldEvaluation& h = e.hold;
  h.geometry.resize(m);
  h.cables.resize(m);
  h.sliding_tensions.setZero(m);
  h.solved = true;
  e.tensions.resize(m);
  e.Q = e.terms.Q_passive;
  bool any_sliding = false;
  for (int k = 0; k < m; ++k) {
    if (!hold.stick[k]) {
      // A sliding cable: the spring of the sliding model.
      const double raw = (p.given[k] + e.terms.delta_L[k]) / e.compliance[k];
      e.slack[k] = raw <= 0;
      e.tensions[k] = h.sliding_tensions[k] = e.slack[k] ? 0.0 : raw;
      any_sliding = true;
      continue;
    }
    cable_geometry(model, q, e.terms, k, h.geometry[k]);
    CableSlips& c = h.cables[k];
    const double material = cable_material(model.cables()[k], p.given[k]);
    if (!solve_cable_slips(h.geometry[k], hold.start[k].rest_lengths, material, c)) h.solved = false;
    e.tensions[k] = c.tensions[0];
    e.slack[k] = c.tensions[0] <= 0.0;
    const auto& pieces = model.cables()[k].pieces;
    for (size_t g = 0; g < pieces.size(); ++g) {
      const model::Joint& j = model.joints()[pieces[g].joint];
      for (int cc = j.coordinate; cc < j.coordinate + j.dof; ++cc) e.Q[cc] -= c.tensions[g + 1] * e.terms.J_L(k, cc);
    }
  }
  if (any_sliding) add_cable_forces(model, e.terms, h.sliding_tensions, p.directions, e.Q);
  // Not NaN: the engine's residual is a max, which a NaN would pass unseen.
  if (!h.solved) e.Q.setConstant(kUnsolvedResidual);
}

void add_hold_jacobian(const Problem& p, Evaluation& e) {
  const auto& model = p.model;
  const int m = model.cable_count(), nq = model.coordinate_count();
  const HoldProblem& hold = *p.hold;
  HoldEvaluation& h = e.hold;
  bool any_sliding = false;
  VectorX column;
  for (int k = 0; k < m; ++k) {
    if (!hold.stick[k]) {
      any_sliding = true;
      continue;
    }
    const model::Cable& cable = model.cables()[k];
    CableSlips& c = h.cables[k];
    const int n = static_cast<int>(cable.pieces.size());
    // The limits' derivatives in β too, where a hole slips (its row depends on them).
    for (int i = 0; i < n; ++i)
      if (c.branch[i] != 0)
        hole_friction_limit(model.friction(), i == 0 ? Eigen::Vector2d::Zero() : h.geometry[k].betas[i - 1],
                            h.geometry[k].betas[i], c.tensions[i], c.tensions[i + 1], &c.limit_gradient[i]);
    // At fixed tensions: each piece's own second derivatives.
    for (int pc = 0; pc < n; ++pc) {
      const model::Joint& j = model.joints()[cable.pieces[pc].joint];
      const double T = c.tensions[pc + 1];
      const int cc = j.coordinate;
      e.dQ_dq(cc, cc) -= T * e.terms.H_L_diagonal(k, cc);
      if (j.dof == 2) {
        e.dQ_dq(cc + 1, cc + 1) -= T * e.terms.H_L_diagonal(k, cc + 1);
        e.dQ_dq(cc, cc + 1) -= T * e.terms.H_L_cross(k, cc);
        e.dQ_dq(cc + 1, cc) -= T * e.terms.H_L_cross(k, cc);
      }
    }
    // Through the tensions: per coordinate d of a joint the cable crosses, ∂R/∂q_d (rows of the
    // holes beside that joint's piece), the slips' response X = −J⁻¹·∂R/∂q_d, and so each piece's
    // dT/dq_d = ∂T/∂L·∂L/∂q_d + ∂T/∂M·(X_g − X_{g+1}).
    column.setZero(n);
    for (int pd = 0; pd < n; ++pd) {
      const model::Joint& jd = model.joints()[cable.pieces[pd].joint];
      for (int kd = 0; kd < jd.dof; ++kd) {
        const int d = jd.coordinate + kd;
        const double dL = e.terms.J_L(k, d);
        const Eigen::Vector2d db = kinematics::bend_direction(jd, kd);
        // Hole pd: its T_out is this piece, its β_out this joint's.
        auto dR = [&](int i, double dT_in, double dT_out, const Eigen::Vector2d& dbeta_in, const Eigen::Vector2d& dbeta_out) {
          const int b = c.branch[i];
          if (b == 0) return 0.0;
          const auto& grad = c.limit_gradient[i];
          const double dcap = grad[4] * dT_in + grad[5] * dT_out + grad.head<2>().dot(dbeta_in) + grad.segment<2>(2).dot(dbeta_out);
          return (dT_out - dT_in) - b * dcap;
        };
        const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
        column[pd] = -dR(pd, 0.0, c.dT_dL[pd + 1] * dL, zero, db);
        if (pd + 1 < n) column[pd + 1] = -dR(pd + 1, c.dT_dL[pd + 1] * dL, 0.0, db, zero);
        // The slips respond only along the run of slipping holes around pd: a stuck hole's row
        // is −κ·s alone, its X zero, and it decouples the rows beside it.
        int lo = pd, hi = pd;
        c.jacobian.solve_local(column, pd, lo, hi);
        // Pieces lo − 1 … hi − 1 see X_g − X_{g+1} ≠ 0, piece pd (lo ≤ pd < hi) its length too.
        for (int pc = std::max(0, lo - 1); pc < hi; ++pc) {
          double dT = c.dT_dM[pc + 1] * (column[pc] - (pc + 1 < n ? column[pc + 1] : 0.0));
          if (pc == pd) dT += c.dT_dL[pc + 1] * dL;
          if (dT == 0.0) continue;
          const model::Joint& jc = model.joints()[cable.pieces[pc].joint];
          for (int cc = jc.coordinate; cc < jc.coordinate + jc.dof; ++cc) e.dQ_dq(cc, d) -= e.terms.J_L(k, cc) * dT;
        }
        column.segment(lo, hi - lo).setZero();
      }
    }
  }
  if (!any_sliding) return;
  // The sliding cables as the displacement solve has them, their tensions eliminated:
  // ∂Q/∂q at fixed T plus ∂Q/∂T·∂T/∂q with T = (u + ΔL)/c.
  add_cable_force_jacobian(model, e.terms, h.sliding_tensions, p.directions, e.dQ_dq);
  cable_force_tension_jacobian(model, e.terms, p.directions, e.dQ_dT);
  e.gradient.resize(nq);
  for (int k = 0; k < m; ++k) {
    if (hold.stick[k] || e.slack[k]) continue;
    stretch_compliance_gradient(model, e.terms, k, p.directions[k], e.gradient);
    const VectorX dT = (e.terms.J_L.row(k).transpose() - h.sliding_tensions[k] * e.gradient) / e.compliance[k];
    e.dQ_dq.noalias() += e.dQ_dT.col(k) * dT.transpose();
  }
}

void start_holes_from(const Evaluation& from, Evaluation& trial) {
  trial.hold.cables.resize(from.hold.cables.size());
  for (size_t k = 0; k < from.hold.cables.size(); ++k) trial.hold.cables[k].slips = from.hold.cables[k].slips;
}

void finish_hold(const Problem& p, const Evaluation& e, StaticsResult& r) {
  const auto& model = p.model;
  const int m = model.cable_count();
  r.displacements = p.given;
  r.stretches = p.given + e.terms.delta_L;
  r.friction_state.resize(m);
  for (int k = 0; k < m; ++k) {
    CableFrictionState& out = r.friction_state[k];
    const model::Cable& cable = model.cables()[k];
    const double material = cable_material(cable, p.given[k]);
    if (p.hold->stick[k]) {
      const CableSlips& c = e.hold.cables[k];
      rest_lengths_after(p.hold->start[k].rest_lengths, material, c.slips, out.rest_lengths);
      out.slips = c.slips;
      continue;
    }
    // A sliding cable: its pieces at their sliding tensions.
    const int n = static_cast<int>(cable.pieces.size());
    const VectorX& factor = e.terms.factor[index_of(p.directions[k])];
    out.rest_lengths.resize(n + 1);
    out.slips.setZero(n);
    double pieces = 0.0;
    for (int g = 0; g < n; ++g) {
      const int j = cable.pieces[g].joint;
      const double L = e.terms.piece_lengths(k, j);
      out.rest_lengths[g + 1] = L * (1.0 - e.tensions[k] * factor[j] / cable.axial_stiffness);
      pieces += out.rest_lengths[g + 1];
    }
    out.rest_lengths[0] = material - pieces;
  }
}

}  // namespace detail

using namespace detail;

void check_friction_state(const model::RobotModel& model, const FrictionState& state) {
  if (static_cast<int>(state.size()) != model.cable_count())
    throw InvalidArgument(fmt::format("friction state: {} cables for the robot's {}", state.size(), model.cable_count()));
  for (int k = 0; k < model.cable_count(); ++k) {
    const model::Cable& cable = model.cables()[k];
    const auto n = static_cast<Eigen::Index>(cable.pieces.size());
    const CableFrictionState& c = state[k];
    if (c.rest_lengths.size() != n + 1)
      throw InvalidArgument(fmt::format("friction state of cable {}: {} rest lengths, expected {} (outside the arm and "
                                        "each of its {} pieces)",
                                        cable.name, c.rest_lengths.size(), n + 1, n));
    if (c.slips.size() != n)
      throw InvalidArgument(fmt::format("friction state of cable {}: {} slips, expected one per hole ({})", cable.name,
                                        c.slips.size(), n));
    for (Eigen::Index i = 0; i < c.rest_lengths.size(); ++i)
      if (!std::isfinite(c.rest_lengths[i]) || c.rest_lengths[i] <= 0)
        throw InvalidArgument(fmt::format("friction state of cable {}: rest length {} is {} m, not a positive number",
                                          cable.name, i, c.rest_lengths[i]));
    if (!c.slips.allFinite())
      throw InvalidArgument(fmt::format("friction state of cable {}: a slip is not a finite number", cable.name));
  }
}

FrictionState sliding_state(const model::RobotModel& model, const StaticsResult& result,
                            const std::vector<FrictionDirection>& directions) {
  if (!result.friction_state.empty()) {
    check_friction_state(model, result.friction_state);
    return result.friction_state;
  }
  validate_directions(model, directions);
  check_start(model, result.joint_angles);
  const int m = model.cable_count();
  if (result.tensions.size() != m || result.displacements.size() != m)
    throw InvalidArgument("friction state: the result has no tension or displacement for every cable");
  ConfigurationTerms terms;
  evaluate_terms(model, result.joint_angles, {}, direction_mask(directions), false, terms);
  FrictionState state(m);
  for (int k = 0; k < m; ++k) {
    const model::Cable& cable = model.cables()[k];
    const int n = static_cast<int>(cable.pieces.size());
    const VectorX& factor = terms.factor[index_of(directions[k])];
    CableFrictionState& c = state[k];
    c.rest_lengths.resize(n + 1);
    c.slips.setZero(n);
    double pieces = 0.0;
    for (int g = 0; g < n; ++g) {
      const int j = cable.pieces[g].joint;
      c.rest_lengths[g + 1] = terms.piece_lengths(k, j) * (1.0 - result.tensions[k] * factor[j] / cable.axial_stiffness);
      pieces += c.rest_lengths[g + 1];
    }
    // The outside length takes what the motor leaves (also the slack of a slack cable).
    c.rest_lengths[0] = cable_material(cable, result.displacements[k]) - pieces;
  }
  check_friction_state(model, state);
  return state;
}

HoldFriction stick_all(const model::RobotModel& model, const std::vector<FrictionDirection>& directions) {
  return {std::vector<bool>(model.cable_count(), true), directions};
}

namespace {

void check_hold_friction(const model::RobotModel& model, const HoldFriction& friction) {
  if (static_cast<int>(friction.stick.size()) != model.cable_count())
    throw InvalidArgument(fmt::format("hold: {} stick flags for {} cables", friction.stick.size(), model.cable_count()));
  validate_directions(model, friction.directions);
}

}  // namespace

StaticsResult solve_hold(const model::RobotModel& model, const VectorX& displacements, const Load& load,
                         const HoldFriction& friction, const StaticsResult& start, const Options& options,
                         Workspace* workspace) {
  const int m = model.cable_count();
  check_hold_friction(model, friction);
  if (displacements.size() != m)
    throw InvalidArgument(fmt::format("expected {} displacements, got {}", m, displacements.size()));
  for (int k = 0; k < m; ++k)
    if (!std::isfinite(displacements[k]))
      throw InvalidArgument(fmt::format("displacement of cable {} is not a finite number", model.cables()[k].name));
  check_start(model, start.joint_angles);
  HoldProblem hold{friction.stick, sliding_state(model, start, friction.directions)};
  // Each hole that changes between stuck and slipping puts a kink in Q(q): a stuck piece holds its
  // joint a thousand times stiffer than a slipping one, so a long Newton step predicted on one set
  // overshoots on the next. Short steps and a patient stall test let the active set settle
  // (docs/statics.md, "Friction that can stick": C-c, 15 g, 52 iterations at 0.01 rad, stalled at 0.2).
  Options hold_options = options;
  hold_options.max_step = std::min(options.max_step, kHoldMaxStep);
  hold_options.stall_window = std::max(options.stall_window, kHoldStallWindow);
  auto once = [&](const StaticsResult& from, bool keep_start_set, bool pseudo_time) {
    Problem p{Mode::Hold, model, load, friction.directions, direction_mask(friction.directions), displacements, {}, {},
              keep_start_set};
    p.pseudo_time = pseudo_time;
    p.hold = &hold;
    State s{from.joint_angles, from.tensions.size() == m ? from.tensions : VectorX::Zero(m),
            limits_at(model, from.joint_angles), {}, from.wall_multipliers};
    StaticsResult r = solve(p, s, hold_options, workspace);
    r.summary.warm_start = true;
    return r;
  };
  StaticsResult r = once(start, true, false);
  if (r.is_converged() || !options.fallbacks) return r;
  // The start's active set failed (a load that folds joints onto their interlocks): the min-map's.
  StaticsResult again = once(start, false, false);
  again.iterations += r.iterations;
  record_fallback(again, r);
  again.summary.min_map_restart = true;
  if (again.is_converged() || options.pseudo_time_steps <= 0) return again;
  StaticsResult pt = once(start, true, true);  // last resort: pseudo-time steps
  pt.iterations += again.iterations;
  record_fallback(pt, again);
  return pt;
}

VectorX piece_tensions(const model::RobotModel& model, const VectorX& q, const FrictionState& state, int cable) {
  if (cable < 0 || cable >= model.cable_count()) throw InvalidArgument(fmt::format("no cable {}", cable));
  check_start(model, q);
  check_friction_state(model, state);
  const model::Cable& c = model.cables()[cable];
  const int n = static_cast<int>(c.pieces.size());
  VectorX T(n + 1);
  const VectorX& rest = state[cable].rest_lengths;
  auto law = [&](double M, double L) { return std::max(0.0, c.axial_stiffness * (1.0 - M / L)); };
  T[0] = law(rest[0], c.outside_length);
  for (int g = 0; g < n; ++g) {
    // As generalized_forces.cpp has it, so that a reported tension is the solve's to the bit.
    const model::CablePiece& piece = c.pieces[g];
    const model::Joint& j = model.joints()[piece.joint];
    const double delta = j.axis == model::JointAxis::XY
                             ? kinematics::piece_length(model, piece, q).delta
                             : kinematics::piece_length(piece, kinematics::bevel_factors(j, q[j.coordinate])).delta;
    T[g + 1] = law(rest[g + 1], piece.rest_length + delta);
  }
  return T;
}

std::vector<HoleFriction> hole_friction(const model::RobotModel& model, const VectorX& q, const FrictionState& state,
                                        int cable) {
  const VectorX T = piece_tensions(model, q, state, cable);
  const model::Cable& c = model.cables()[cable];
  const int n = static_cast<int>(c.pieces.size());
  std::vector<HoleFriction> holes(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d beta_in =
        i == 0 ? Eigen::Vector2d::Zero() : kinematics::bend_vector(model.joints()[c.pieces[i - 1].joint], q);
    const Eigen::Vector2d beta_out = kinematics::bend_vector(model.joints()[c.pieces[i].joint], q);
    holes[i].force = T[i + 1] - T[i];
    holes[i].limit = hole_friction_limit(model.friction(), beta_in, beta_out, T[i], T[i + 1]);
    holes[i].slip = state[cable].slips[i];
  }
  return holes;
}

bool slide_cable(const model::RobotModel& model, const VectorX& q, const FrictionState& state, int cable,
                 double displacement, FrictionState& next) {
  if (cable < 0 || cable >= model.cable_count()) throw InvalidArgument(fmt::format("no cable {}", cable));
  check_start(model, q);
  check_friction_state(model, state);
  if (!std::isfinite(displacement)) throw InvalidArgument("slide_cable: the displacement is not a finite number");
  ConfigurationTerms terms;
  evaluate_terms(model, q, {}, direction_mask(uniform_directions(model, FrictionDirection::None)), false, terms);
  CableGeometry g;
  cable_geometry(model, q, terms, cable, g);
  CableSlips c;
  const double material = cable_material(model.cables()[cable], displacement);
  const bool ok = solve_cable_slips(g, state[cable].rest_lengths, material, c);
  next = state;
  if (!ok) return false;
  rest_lengths_after(state[cable].rest_lengths, material, c.slips, next[cable].rest_lengths);
  next[cable].slips = c.slips;
  return true;
}

}  // namespace slender::statics
