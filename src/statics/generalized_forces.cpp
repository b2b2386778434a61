#include "slender/statics/generalized_forces.hpp"

#include <cmath>

#include "slender/kinematics/cable_kinematics.hpp"
#include "slender/statics/friction.hpp"

namespace slender::statics {

namespace {

using kinematics::bend_direction;
using kinematics::bend_vector;
using kinematics::JointStep;

Matrix3 skew(const Vector3& v) {
  Matrix3 S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

int index_of(FrictionDirection d) { return static_cast<int>(d); }

// Step size for the central differences of one joint's analytic first derivatives, which give
// its own second derivatives (truncation and round-off both about 1e-12 of the step's size).
constexpr double kSecondDerivativeStep = 1e-6;

// Bend vector of the joint before disk i (zero at the base disk).
Eigen::Vector2d beta_in_at(const model::RobotModel& model, const VectorX& q, int disk) {
  return disk == 0 ? Eigen::Vector2d::Zero() : bend_vector(model.joints()[disk - 1], q);
}

// Values: the cumulative factors Π_{i≤j} x_i per direction in use.
void evaluate_friction(const model::RobotModel& model, const VectorX& q, const DirectionMask& used, ConfigurationTerms& t) {
  const int n = model.joint_count();
  const auto& friction = model.friction();
  for (int dir = 0; dir < 3; ++dir) {
    t.factor[dir].setOnes(n);
    if (!used[dir] || dir == index_of(FrictionDirection::None)) continue;
    const auto direction = static_cast<FrictionDirection>(dir);
    double cumulative = 1.0;
    for (int i = 0; i < n; ++i) {
      cumulative *= tension_ratio(friction, beta_in_at(model, q, i), bend_vector(model.joints()[i], q), direction);
      t.factor[dir][i] = cumulative;
    }
  }
}

// Derivatives: ∂ln x_i with respect to the outgoing joint i and the incoming joint i − 1.
void evaluate_friction_derivatives(const model::RobotModel& model, const VectorX& q, const DirectionMask& used,
                                   ConfigurationTerms& t) {
  const int n = model.joint_count(), nq = model.coordinate_count();
  const auto& friction = model.friction();
  for (int dir = 0; dir < 3; ++dir) {
    t.dlog_own[dir].setZero(nq);
    t.dlog_next[dir].setZero(nq);
    if (!used[dir] || dir == index_of(FrictionDirection::None)) continue;
    const auto direction = static_cast<FrictionDirection>(dir);
    for (int i = 0; i < n; ++i) {
      const model::Joint& jo = model.joints()[i];
      Eigen::Vector4d g;  // ∂x/∂β_in, ∂x/∂β_out
      const double x = tension_ratio(friction, beta_in_at(model, q, i), bend_vector(jo, q), direction, g);
      for (int k = 0; k < jo.dof; ++k) t.dlog_own[dir][jo.coordinate + k] = g.tail<2>().dot(bend_direction(jo, k)) / x;
      if (i == 0) continue;
      const model::Joint& ji = model.joints()[i - 1];
      for (int k = 0; k < ji.dof; ++k) t.dlog_next[dir][ji.coordinate + k] = g.head<2>().dot(bend_direction(ji, k)) / x;
    }
  }
}

std::vector<kinematics::BevelFactors> bevel_factors_at(const model::RobotModel& model, const VectorX& q) {
  std::vector<kinematics::BevelFactors> factors(model.joint_count());
  for (int ji = 0; ji < model.joint_count(); ++ji) {
    const auto& joint = model.joints()[ji];
    if (joint.axis != model::JointAxis::XY) factors[ji] = kinematics::bevel_factors(joint, q[joint.coordinate]);
  }
  return factors;
}

// Values: length changes, their first derivatives and the pieces' lengths.
void evaluate_cables(const model::RobotModel& model, const VectorX& q, ConfigurationTerms& t) {
  const int m = model.cable_count(), nq = model.coordinate_count();
  t.delta_L.setZero(m);
  t.J_L.setZero(m, nq);
  t.piece_lengths.setZero(m, model.joint_count());
  const auto factors = bevel_factors_at(model, q);
  for (int k = 0; k < m; ++k) {
    for (const auto& piece : model.cables()[k].pieces) {
      const model::Joint& j = model.joints()[piece.joint];
      const auto pl = j.axis == model::JointAxis::XY ? kinematics::piece_length(model, piece, q)
                                                     : kinematics::piece_length(piece, factors[piece.joint]);
      t.delta_L[k] += pl.delta;
      t.piece_lengths(k, piece.joint) = piece.rest_length + pl.delta;
      for (int c = 0; c < j.dof; ++c) t.J_L(k, j.coordinate + c) = pl.d_dq[c];
    }
  }
}

// Derivatives: each piece's second derivatives with respect to its own joint.
void evaluate_cable_derivatives(const model::RobotModel& model, const VectorX& q, ConfigurationTerms& t) {
  const int m = model.cable_count(), nq = model.coordinate_count();
  t.H_L_diagonal.setZero(m, nq);
  t.H_L_cross.setZero(m, nq);
  t.H_L_skip.setZero(m, nq);
  const auto factors = bevel_factors_at(model, q);
  VectorX qp = q, qm = q;  // only the joint in question differs, and is put back
  for (int k = 0; k < m; ++k) {
    for (const auto& piece : model.cables()[k].pieces) {
      const model::Joint& j = model.joints()[piece.joint];
      if (j.dof == 1) {
        t.H_L_diagonal(k, j.coordinate) =
            piece.lever == 0 ? 0.0 : std::abs(piece.lever) * factors[piece.joint].curvature[kinematics::bevel_side(piece.lever)];
        continue;
      }
      // Chords: central differences of the analytic first derivative; row b of the joint's own
      // Hessian gives the diagonal and the pairs (b − 1, b) and (0, 2) before it.
      for (int b = 0; b < j.dof; ++b) {
        const int c = j.coordinate + b;
        qp[c] += kSecondDerivativeStep;
        qm[c] -= kSecondDerivativeStep;
        const auto lp = kinematics::piece_length(model, piece, qp), lm = kinematics::piece_length(model, piece, qm);
        qp[c] = qm[c] = q[c];
        const Eigen::Vector3d d2 = (lp.d_dq - lm.d_dq) / (2 * kSecondDerivativeStep);
        t.H_L_diagonal(k, c) = d2[b];
        if (b >= 1) t.H_L_cross(k, c - 1) = d2[b - 1];
        if (b == 2) t.H_L_skip(k, j.coordinate) = d2[0];
      }
    }
  }
}

// Suffix sums over the points distal of each joint j (every disk after it and the tool): force
// F_j, Σ p×f and Σ p·fᵀ, kept in the terms for the derivatives at the same q.
void distal_loads(const model::RobotModel& model, const Load& load, ConfigurationTerms& t) {
  auto& d = t.distal;
  const int n = model.joint_count();
  const auto& X_WD = t.kinematics.X_WD;
  const Vector3& g = model.gravity_W();
  d.F.resize(n);
  d.N.resize(n);
  d.S.resize(n);
  Vector3 F_sum = (model.tool_mass() + load.payload_mass) * g + load.tool_force_W;
  const Vector3 p_T = t.kinematics.X_WT.translation();
  Vector3 N_sum = p_T.cross(F_sum);
  Matrix3 S_sum = p_T * F_sum.transpose();
  t.wall_contacts.clear();
  for (int j = n - 1; j >= 0; --j) {
    const Vector3& p = X_WD[j + 1].translation();
    Vector3 f = model.joints()[j].disk_mass * g;
    for (const Channel& channel : load.channels) {
      ConfigurationTerms::WallContact contact;
      contact.force = channel.force_on(p, &contact.df_dp);
      if (contact.force.isZero(0.0)) continue;
      contact.disk = j + 1;
      f += contact.force;
      t.wall_contacts.push_back(contact);
    }
    F_sum += f;
    N_sum += p.cross(f);
    S_sum += p * f.transpose();
    d.F[j] = F_sum;
    d.N[j] = N_sum;
    d.S[j] = S_sum;
  }
}

// Values: gravity, external load and elasticity.
void evaluate_passive(const model::RobotModel& model, const VectorX& q, const Load& load, ConfigurationTerms& t) {
  distal_loads(model, load, t);
  const auto& d = t.distal;
  const auto& X_WD = t.kinematics.X_WD;
  const auto& w = t.twists.w_W;
  const auto& v = t.twists.v_W;
  const Vector3& M = load.tool_moment_W;
  t.Q_passive.resize(model.coordinate_count());
  for (const model::Joint& j : model.joints()) {
    const int ji = static_cast<int>(&j - model.joints().data());
    const Vector3& o = X_WD[ji + 1].translation();
    for (int k = 0; k < j.dof; ++k) {
      const int c = j.coordinate + k;
      t.Q_passive[c] =
          d.F[ji].dot(v.col(c)) + w.col(c).dot(d.N[ji] - o.cross(d.F[ji])) + M.dot(w.col(c)) - j.elastic_moment(k, q[c]);
    }
  }
}

// Derivatives: ∂Q_passive/∂q.
void evaluate_passive_derivatives(const model::RobotModel& model, const VectorX& q, const Load& load,
                                  ConfigurationTerms& t) {
  const int n = model.joint_count(), nq = model.coordinate_count();
  const auto& distal_sums = t.distal;  // from the values at this q
  const auto& X_WD = t.kinematics.X_WD;
  const auto& w = t.twists.w_W;
  const auto& v = t.twists.v_W;
  const Vector3& M = load.tool_moment_W;
  const auto& F = distal_sums.F;
  std::vector<Matrix3> S_rho(n);
  Eigen::Matrix<double, 3, Eigen::Dynamic> U(3, nq);
  for (const model::Joint& j : model.joints()) {
    const int ji = static_cast<int>(&j - model.joints().data());
    S_rho[ji] = distal_sums.S[ji] - X_WD[ji + 1].translation() * F[ji].transpose();
    // U_c = Σ (∂p/∂q_c) × f over the distal points.
    for (int c = j.coordinate; c < j.coordinate + j.dof; ++c)
      U.col(c) = v.col(c).cross(F[ji]) + S_rho[ji] * w.col(c) - S_rho[ji].trace() * w.col(c);
  }
  // Off the diagonal blocks, ∂Q_c/∂q_d = w_c·U_d (joint of c proximal of d's, d at or after the
  // joint's first coordinate) or w_d·U_c + M·(w_d × w_c) = w_d·(U_c + w_c × M) (distal, d before
  // it). Sums of three products each, written out: a matrix product packs its operands first,
  // which costs more than these sums (the same sums, in the same order).
  Eigen::Matrix<double, 3, Eigen::Dynamic> U_moment(3, nq);
  for (int c = 0; c < nq; ++c) U_moment.col(c) = U.col(c) + w.col(c).cross(M);
  t.dQ_passive.resize(nq, nq);
  for (int d = 0; d < nq; ++d)
    for (const model::Joint& j : model.joints())
      for (int c = j.coordinate; c < j.coordinate + j.dof; ++c) {
        double h = 0.0;
        if (d < j.coordinate) {
          for (int k = 0; k < 3; ++k) h += U_moment(k, c) * w(k, d);
        } else {
          for (int k = 0; k < 3; ++k) h += w(k, c) * U(k, d);
        }
        t.dQ_passive(c, d) = h;
      }
  for (const model::Joint& j : model.joints()) {
    const int ji = static_cast<int>(&j - model.joints().data());
    const int first = j.coordinate, end = j.coordinate + j.dof;
    // Its own block: second derivatives of its own step.
    for (int d = first; d < end; ++d) {
      SecondDerivativeSteps steps;  // one pair of steps per d, for every c of the joint
      second_derivative_steps(j, q, d - first, steps);
      for (int c = first; c < end; ++c) {
        Vector3 P_ab, Omega_ab;
        second_derivatives_from(j, steps, c - first, P_ab, Omega_ab);
        const Matrix3& R_WP = X_WD[ji].linear();
        const Vector3 v_ab = R_WP * P_ab, w_ab = R_WP * Omega_ab;
        double h = F[ji].dot(v_ab) + ((skew(w_ab) + skew(w.col(c)) * skew(w.col(d))) * S_rho[ji]).trace() + M.dot(w_ab);
        if (c == d) h -= j.elastic_slope(c - first, q[c]);
        t.dQ_passive(c, d) = h;
      }
    }
  }
  // A wall's push depends on where its disk is: + (∂p/∂q_c)ᵀ·∂f/∂p·(∂p/∂q_d) over the coordinates
  // proximal of the disk, ∂p/∂q_c = v_c + w_c × (p − o_j(c)) (the constant-force part is above).
  for (const auto& contact : t.wall_contacts) {
    const Vector3& p = X_WD[contact.disk].translation();
    const int moved = model.joints()[contact.disk - 1].coordinate + model.joints()[contact.disk - 1].dof;
    Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, moved);
    for (int ji = 0; ji < contact.disk; ++ji) {
      const model::Joint& j = model.joints()[ji];
      const Vector3 lever = p - X_WD[ji + 1].translation();
      for (int c = j.coordinate; c < j.coordinate + j.dof; ++c) J.col(c) = v.col(c) + w.col(c).cross(lever);
    }
    t.dQ_passive.topLeftCorner(moved, moved).noalias() += J.transpose() * contact.df_dp * J;
  }
}

}  // namespace

// Second derivatives of one joint's step, for coordinate pair (a, b) of that joint, in the
// proximal disk frame: ∂²P/∂q_a∂q_b and ∂Ω_a/∂q_b.
void second_derivative_steps(const model::Joint& joint, const VectorX& q, int b, SecondDerivativeSteps& steps) {
  const Eigen::Vector2d beta = bend_vector(joint, q);
  if (!joint.twists) {
    const Eigen::Vector2d eb = bend_direction(joint, b);
    kinematics::joint_step(joint.segment_length, beta + kSecondDerivativeStep * eb, steps.plus);
    kinematics::joint_step(joint.segment_length, beta - kSecondDerivativeStep * eb, steps.minus);
    return;
  }
  const double psi = kinematics::twist_angle(joint, q);
  const Eigen::Vector2d eb = bend_direction(joint, b);  // zero for the twist
  const double et = joint.is_twist(b) ? 1.0 : 0.0;
  kinematics::joint_step(joint.segment_length, beta + kSecondDerivativeStep * eb, psi + kSecondDerivativeStep * et,
                         steps.plus);
  kinematics::joint_step(joint.segment_length, beta - kSecondDerivativeStep * eb, psi - kSecondDerivativeStep * et,
                         steps.minus);
}

void second_derivatives_from(const model::Joint& joint, const SecondDerivativeSteps& steps, int a, Vector3& P_ab,
                             Vector3& Omega_ab) {
  if (!joint.twists) {
    const Eigen::Vector2d ea = bend_direction(joint, a);
    P_ab = (steps.plus.dP_dbeta - steps.minus.dP_dbeta) * ea / (2 * kSecondDerivativeStep);
    Omega_ab = (steps.plus.omega_dbeta - steps.minus.omega_dbeta) * ea / (2 * kSecondDerivativeStep);
    return;
  }
  using kinematics::step_angular;
  using kinematics::step_linear;
  P_ab = (step_linear(joint, steps.plus, a) - step_linear(joint, steps.minus, a)) / (2 * kSecondDerivativeStep);
  Omega_ab = (step_angular(joint, steps.plus, a) - step_angular(joint, steps.minus, a)) / (2 * kSecondDerivativeStep);
}

void joint_step_second_derivatives(const model::Joint& joint, const VectorX& q, int a, int b, Vector3& P_ab, Vector3& Omega_ab) {
  SecondDerivativeSteps steps;
  second_derivative_steps(joint, q, b, steps);
  second_derivatives_from(joint, steps, a, P_ab, Omega_ab);
}

DirectionMask direction_mask(const std::vector<FrictionDirection>& directions) {
  DirectionMask mask{false, false, false};
  for (auto d : directions) mask[index_of(d)] = true;
  return mask;
}

void evaluate_terms(const model::RobotModel& model, const VectorX& q, const Load& load, const DirectionMask& used,
                    bool with_derivatives, ConfigurationTerms& terms) {
  kinematics::forward(model, q, terms.kinematics);
  kinematics::joint_twists(model, q, terms.kinematics, terms.twists);
  evaluate_cables(model, q, terms);
  evaluate_friction(model, q, used, terms);
  evaluate_passive(model, q, load, terms);
  terms.has_derivatives = false;
  if (with_derivatives) add_derivatives(model, q, load, used, terms);
}

void add_derivatives(const model::RobotModel& model, const VectorX& q, const Load& load, const DirectionMask& used,
                     ConfigurationTerms& terms) {
  evaluate_cable_derivatives(model, q, terms);
  evaluate_friction_derivatives(model, q, used, terms);
  evaluate_passive_derivatives(model, q, load, terms);
  terms.has_derivatives = true;
}

void add_cable_forces(const model::RobotModel& model, const ConfigurationTerms& terms, const VectorX& tensions,
                      const std::vector<FrictionDirection>& directions, VectorX& Q) {
  for (int k = 0; k < model.cable_count(); ++k) {
    const VectorX& factor = terms.factor[index_of(directions[k])];
    for (const auto& piece : model.cables()[k].pieces) {
      const model::Joint& j = model.joints()[piece.joint];
      for (int c = j.coordinate; c < j.coordinate + j.dof; ++c)
        Q[c] -= tensions[k] * factor[piece.joint] * terms.J_L(k, c);
    }
  }
}

void cable_force_tension_jacobian(const model::RobotModel& model, const ConfigurationTerms& terms,
                                  const std::vector<FrictionDirection>& directions, MatrixX& dQ_dT) {
  dQ_dT.setZero(model.coordinate_count(), model.cable_count());
  for (int k = 0; k < model.cable_count(); ++k) {
    const VectorX& factor = terms.factor[index_of(directions[k])];
    for (const auto& piece : model.cables()[k].pieces) {
      const model::Joint& j = model.joints()[piece.joint];
      for (int c = j.coordinate; c < j.coordinate + j.dof; ++c) dQ_dT(c, k) = -factor[piece.joint] * terms.J_L(k, c);
    }
  }
}

void add_cable_force_jacobian(const model::RobotModel& model, const ConfigurationTerms& terms, const VectorX& tensions,
                              const std::vector<FrictionDirection>& directions, MatrixX& dQ) {
  const int nq = model.coordinate_count();
  std::vector<int> joint_of(nq);
  for (const model::Joint& j : model.joints())
    for (int k = 0; k < j.dof; ++k) joint_of[j.coordinate + k] = static_cast<int>(&j - model.joints().data());
  // Φ^δ_c = Σ_{k in δ} T_k·∂L_{k,j(c)}/∂q_c: the cable forces before the friction factors.
  for (int dir = 0; dir < 3; ++dir) {
    VectorX phi = VectorX::Zero(nq);
    bool any = false;
    for (int k = 0; k < model.cable_count(); ++k) {
      if (index_of(directions[k]) != dir) continue;
      any = true;
      phi += tensions[k] * terms.J_L.row(k).transpose();
    }
    if (!any) continue;
    const VectorX& factor = terms.factor[dir];
    const bool frictionless = dir == index_of(FrictionDirection::None);
    for (int c = 0; c < nq; ++c) {
      const int jc = joint_of[c];
      const double base = factor[jc] * phi[c];
      if (base != 0.0 && !frictionless) {
        // ∂ln Π_{i≤jc} x_i/∂q_d: x_{j(d)} and x_{j(d)+1} depend on q_d.
        for (int d = 0; d < nq; ++d) {
          const int jd = joint_of[d];
          if (jd > jc) break;
          const double dlog = terms.dlog_own[dir][d] + (jd < jc ? terms.dlog_next[dir][d] : 0.0);
          dQ(c, d) -= base * dlog;
        }
      }
    }
    // Second derivatives of each piece's length with respect to its own joint.
    for (int k = 0; k < model.cable_count(); ++k) {
      if (index_of(directions[k]) != dir) continue;
      for (const auto& piece : model.cables()[k].pieces) {
        const model::Joint& j = model.joints()[piece.joint];
        const double s = tensions[k] * factor[piece.joint];
        const int c = j.coordinate;
        dQ(c, c) -= s * terms.H_L_diagonal(k, c);
        for (int b = 1; b < j.dof; ++b) {
          dQ(c + b, c + b) -= s * terms.H_L_diagonal(k, c + b);
          dQ(c + b - 1, c + b) -= s * terms.H_L_cross(k, c + b - 1);
          dQ(c + b, c + b - 1) -= s * terms.H_L_cross(k, c + b - 1);
        }
        if (j.dof == 3) {
          dQ(c, c + 2) -= s * terms.H_L_skip(k, c);
          dQ(c + 2, c) -= s * terms.H_L_skip(k, c);
        }
      }
    }
  }
}

double stretch_compliance(const model::RobotModel& model, const ConfigurationTerms& terms, int cable,
                          FrictionDirection direction) {
  const model::Cable& c = model.cables()[cable];
  const VectorX& factor = terms.factor[index_of(direction)];
  double sum = c.outside_length;
  for (const auto& piece : c.pieces) sum += factor[piece.joint] * terms.piece_lengths(cable, piece.joint);
  return sum / c.axial_stiffness;
}

void stretch_compliance_gradient(const model::RobotModel& model, const ConfigurationTerms& terms, int cable,
                                 FrictionDirection direction, Eigen::Ref<VectorX> gradient) {
  const model::Cable& c = model.cables()[cable];
  const int dir = index_of(direction);
  const VectorX& factor = terms.factor[dir];
  gradient.setZero();
  // suffix[g] = Σ_{g' ≥ g} Π_{i≤g'} x_i·L_{k,g'}
  const int a = c.anchor_joint;
  std::vector<double> suffix(a + 2, 0.0);
  for (int g = a; g >= 0; --g) suffix[g] = suffix[g + 1] + factor[g] * terms.piece_lengths(cable, g);
  for (int g = 0; g <= a; ++g) {
    const model::Joint& j = model.joints()[g];
    for (int k = 0; k < j.dof; ++k) {
      const int d = j.coordinate + k;
      double value = factor[g] * terms.J_L(cable, d);
      if (dir != index_of(FrictionDirection::None))
        value += terms.dlog_own[dir][d] * suffix[g] + terms.dlog_next[dir][d] * suffix[g + 1];
      gradient[d] = value / c.axial_stiffness;
    }
  }
}

}  // namespace slender::statics
