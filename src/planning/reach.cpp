#include "slender/planning/reach.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Cholesky>
#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/kinematics/forward_kinematics.hpp"
#include "slender/statics/solvers.hpp"

namespace slender::planning {

const char* to_string(ReachStatus status) {
  switch (status) {
    case ReachStatus::Reached: return "reached";
    case ReachStatus::OutOfReach: return "out of reach";
    case ReachStatus::NotHeld: return "not held";
    case ReachStatus::Collision: return "collision";
  }
  return "?";
}

void ReachOptions::validate() const {
  if (max_iterations < 1) throw InvalidArgument("reach: max_iterations must be at least 1");
  if (max_starts < 1) throw InvalidArgument("reach: max_starts must be at least 1");
  if (max_corrections < 0) throw InvalidArgument("reach: max_corrections must not be negative");
  if (!(damping > 0.0)) throw InvalidArgument("reach: damping must be positive");
  if (!(orientation_weight > 0.0)) throw InvalidArgument("reach: orientation_weight must be positive");
  if (!(position_tolerance > 0.0)) throw InvalidArgument("reach: position_tolerance must be positive");
  if (!(angle_tolerance > 0.0)) throw InvalidArgument("reach: angle_tolerance must be positive");
  if (!std::isfinite(min_clearance)) throw InvalidArgument("reach: min_clearance must be finite");
  if (tip_sections < 0) throw InvalidArgument("reach: tip_sections must not be negative");
  statics.validate();
}

namespace {

Matrix3 skew(const Vector3& v) {
  Matrix3 S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

/// The residual of the search: the nozzle's position error and the weighted direction error.
using Vector6d = Eigen::Matrix<double, 6, 1>;
/// Per unknown of the search (the tip sections' configuration numbers, as many as the robot has).
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

/// The search keeps every tip disk's rim this far from the liners and the axial walls [m] ...
constexpr double kClearanceMargin = 1.0e-3;
/// ... with this weight on the shortfall (1: a millimetre of shortfall costs as much as a
/// millimetre of nozzle error).
constexpr double kClearanceWeight = 1.0;

/// The statics of the search's rounds is solved to this residual [N·m] and section-sum error [rad]
/// (a joint to about 1e-4 rad: enough to take its split), the last round's then polished to the
/// options' tolerances from there.
constexpr double kRoundResidual = 1e-5;
constexpr double kRoundConstraint = 1e-8;

/// Radical inverse of i in base b (the Halton sequence), in [0, 1).
double radical_inverse(int i, int b) {
  double f = 1.0, r = 0.0;
  while (i > 0) {
    f /= b;
    r += f * (i % b);
    i /= b;
  }
  return r;
}

/// Structured starts: S-shapes that first bend away from the liner the tool must face, then back
/// past it (towards +y of the tip base is outward at the default work site; both signs are tried),
/// in and out of the plane. Each is the (towards x, towards y) bending sums [deg] of a proximal, a
/// middle and a distal tip section: the shape of three tip sections, drawn for the default robot's.
using ShapeProfile = std::array<std::array<double, 2>, 3>;
constexpr std::array<ShapeProfile, 6> kShapeStarts{{
    {{{0, -40}, {0, 40}, {0, 80}}},
    {{{0, 40}, {0, -40}, {0, -80}}},
    {{{30, -50}, {-40, 60}, {0, 75}}},
    {{{-30, -50}, {40, 60}, {0, 75}}},
    {{{0, -60}, {0, 70}, {0, 70}}},
    {{{0, 60}, {0, -70}, {0, -70}}},
}};

/// A shape's numbers for a tip of `dofs.size()` sections (each 1 or 2 numbers) [rad]: the profile
/// resampled linearly along the tip (section i's middle at (i + ½)/N of it) and scaled by 3/N, so
/// that the tip bends as much in all as three sections of the profile would; a 1-DoF section takes
/// the towards-y entry (its θ bends towards y). Three sections take the profile as it is, exactly.
VectorX shape_numbers(const ShapeProfile& shape, const std::vector<int>& dofs) {
  const int rows = static_cast<int>(shape.size());
  const int sections = static_cast<int>(dofs.size());
  const double scale = static_cast<double>(rows) / sections;
  std::vector<double> u;
  for (int i = 0; i < sections; ++i) {
    // Section i's middle in profile rows: ((2i + 1)·rows − N) / 2N, an integer for N = rows.
    const double at = std::clamp(static_cast<double>((2 * i + 1) * rows - sections) / (2.0 * sections), 0.0,
                                 static_cast<double>(rows - 1));
    const int r0 = static_cast<int>(at), r1 = std::min(r0 + 1, rows - 1);
    const double w = at - r0;
    std::array<double, 2> entry{};
    for (int d = 0; d < 2; ++d) entry[d] = w == 0.0 ? shape[r0][d] : (1.0 - w) * shape[r0][d] + w * shape[r1][d];
    if (dofs[i] == 2) u.push_back(units::deg_to_rad(scale * entry[0]));
    u.push_back(units::deg_to_rad(scale * entry[1]));
  }
  return Eigen::Map<const VectorX>(u.data(), static_cast<Eigen::Index>(u.size()));
}

/// The first n primes: the Halton sequence's bases, one per unknown.
std::vector<int> first_primes(int n) {
  std::vector<int> primes;
  for (int c = 2; static_cast<int>(primes.size()) < n; ++c)
    if (std::none_of(primes.begin(), primes.end(), [c](int p) { return c % p == 0; })) primes.push_back(c);
  return primes;
}

/// The first of the sections that place the tool: the last `count` sections, or with 0 the last
/// section and those before it of the same stage (the default robot's three "tip" sections).
int first_tip_section(const model::RobotModel& model, int count) {
  const int n = model.section_count();
  if (count > n)
    throw InvalidArgument(fmt::format("reach: {} tip sections asked for, but the robot has {} sections", count, n));
  if (count > 0) return n - count;
  int first = n - 1;
  while (first > 0 && model.sections()[first - 1].stage == model.sections()[n - 1].stage) --first;
  return first;
}

}  // namespace

struct ReachSolver::Impl {
  Impl(const FeedMount& mt, const Combustor& c, const DistanceChecker& ch, double f,
       const kinematics::SectionConfiguration& b, const ToolGeometry& t, ReachOptions o)
      : mount(mt), combustor(c), checker(ch), model(mt.model()), split_map(kinematics::even_split_map(model)), feed(f),
        tool(t), options(std::move(o)), body(b) {}
  const FeedMount& mount;
  Combustor combustor;
  const DistanceChecker& checker;
  const model::RobotModel& model;
  kinematics::EvenSplitMap split_map;  ///< the even split of the configuration numbers
  double feed;
  ToolGeometry tool;
  ReachOptions options;
  kinematics::SectionConfiguration body;
  VectorX x_body;                 ///< all configuration numbers of `body`
  int first_number = 0;           ///< the unknowns: the numbers of x from this one on (the tip sections')
  int unknowns = 0;               ///< how many
  std::vector<int> tip_dofs;      ///< per tip section, its numbers (1 or 2)
  int first_joint = 0;            ///< first joint moved by an unknown
  std::vector<int> coord_var;     ///< per coordinate from first_joint's: which unknown, −1 none
  std::vector<double> coord_factor;
  VectorX lo, hi;                 ///< the box on the unknowns
  VectorX q_fixed;                ///< the body's coordinates (its loaded split with statics)
  Isometry3 X_W_first = Isometry3::Identity();  ///< the disk frame at first_joint, in W at the feed
  statics::StaticsResult site;
  bool has_site = false;
  bool with_penalty = true;        ///< the soft clearance term in the search (with_clearance)
  statics::Options round_statics;  ///< the rounds' statics: the options' with kRoundResidual at most
  bool polish = false;             ///< the rounds' statics is looser than the verdict's
  double disk_reach = 0.0;         ///< a tip disk's rim from its centre, at most [m]
  mutable statics::Workspace workspace;
  mutable std::vector<Isometry3> frames;
  mutable std::vector<kinematics::JointStep> steps;

  // Kinematics on the fixed body: tool pose and its Jacobian per unknown.
  struct Pose {
    Isometry3 X_WT = Isometry3::Identity();
    Matrix6X J;  // rows: v of the tool origin, ω; a column per unknown
  };

  /// The arm's coordinates: the fixed body's, the even split of u on the tip plus `split` (a
  /// per-section-zero-sum redistribution of the tip's joints, e.g. the statics' at a nearby shape).
  VectorX coordinates(const VectorX& u, const VectorX* split = nullptr) const {
    VectorX q = q_fixed;
    const int c0 = model.joints()[first_joint].coordinate;
    for (size_t k = 0; k < coord_var.size(); ++k)
      if (coord_var[k] >= 0) q[c0 + static_cast<int>(k)] = coord_factor[k] * u[coord_var[k]];
    if (split) q.tail(split->size()) += *split;
    return q;
  }

  void pose(const VectorX& u, bool jacobian, Pose& out, const VectorX* split = nullptr) const {
    const auto& joints = model.joints();
    const int n = model.joint_count();
    const VectorX q = coordinates(u, split);
    frames[0] = X_W_first;
    for (int i = first_joint; i < n; ++i) {
      kinematics::JointStep& st = steps[i - first_joint];
      kinematics::joint_step(joints[i], q, st);
      const Isometry3& P = frames[i - first_joint];
      Isometry3& C = frames[i - first_joint + 1];
      C.linear().noalias() = P.linear() * st.R;
      C.translation().noalias() = P.translation() + P.linear() * st.P;
      C.makeAffine();
    }
    out.X_WT = frames[n - first_joint] * model.X_LT();
    if (!jacobian) return;
    out.J.setZero(6, unknowns);
    const Vector3 p_WT = out.X_WT.translation();
    const int c0 = joints[first_joint].coordinate;
    for (int i = first_joint; i < n; ++i) {
      const model::Joint& j = joints[i];
      const kinematics::JointStep& st = steps[i - first_joint];
      const Matrix3& R_WP = frames[i - first_joint].linear();
      const Vector3& o_WC = frames[i - first_joint + 1].translation();
      for (int k = 0; k < j.dof; ++k) {
        const int local = j.coordinate + k - c0;
        const int a = coord_var[local];
        if (a < 0) continue;
        const Vector3 w = R_WP * kinematics::step_angular(j, st, k);
        const Vector3 v = R_WP * kinematics::step_linear(j, st, k) + w.cross(p_WT - o_WC);
        out.J.block<3, 1>(0, a) += coord_factor[local] * v;
        out.J.block<3, 1>(3, a) += coord_factor[local] * w;
      }
    }
  }

  VectorX unknowns_of(const kinematics::SectionConfiguration& config) const {
    const VectorX u = kinematics::configuration_numbers(model, config).tail(unknowns);
    return u.cwiseMax(lo).cwiseMin(hi);
  }

  kinematics::SectionConfiguration configuration_of(const VectorX& u) const {
    VectorX x = x_body;
    x.tail(unknowns) = u;
    return kinematics::configuration_from_numbers(model, x);
  }

  /// The soft clearance term of the search, on the tip's disks (the body is fixed): for every disk
  /// centre closer than its rim radius plus kClearanceMargin to the inner liner, the outer liner or
  /// an axial wall, a residual kClearanceWeight·(shortfall). Adds its cost, and with `jac` its
  /// Gauss–Newton terms, from the frames of the last pose().
  double clearance_penalty(bool jac, MatrixX& H, VectorX& g) const {
    const Combustor& cb = combustor;
    const Vector3& axis = cb.axis_direction_W;
    const int n = model.joint_count();
    const int c0 = model.joints()[first_joint].coordinate;
    double cost = 0.0;
    Matrix3X V = Matrix3X::Zero(3, unknowns), W = V, Z = V, Jp(3, unknowns);
    Eigen::RowVectorXd row(unknowns);
    for (int i = first_joint; i < n; ++i) {
      const int li = i - first_joint;
      if (jac) {
        const model::Joint& j = model.joints()[i];
        const kinematics::JointStep& st = steps[li];
        const Matrix3& R_WP = frames[li].linear();
        const Vector3& o = frames[li + 1].translation();
        for (int k = 0; k < j.dof; ++k) {
          const int local = j.coordinate + k - c0;
          const int a = coord_var[local];
          if (a < 0) continue;
          const Vector3 w = coord_factor[local] * (R_WP * kinematics::step_angular(j, st, k));
          const Vector3 v = coord_factor[local] * (R_WP * kinematics::step_linear(j, st, k));
          V.col(a) += v;
          W.col(a) += w;
          Z.col(a) += w.cross(o);
        }
      }
      const Vector3 p = frames[li + 1].translation();
      const Vector3 rel = p - cb.axis_point_W;
      const double along = axis.dot(rel);
      const Vector3 radial_vec = rel - along * axis;
      const double rho = radial_vec.norm();
      const Vector3 radial = radial_vec / rho;
      // (distance to the surface, its gradient in p): inner liner, outer liner, the two axial walls.
      const std::array<std::pair<double, Vector3>, 4> gaps{{
          {rho - cb.inner_radius(), radial},
          {cb.outer_radius() - rho, -radial},
          {0.5 * cb.axial_depth - along, -axis},
          {0.5 * cb.axial_depth + along, axis},
      }};
      for (const auto& [gap, grad] : gaps) {
        const double shortfall = disk_reach + kClearanceMargin - gap;
        if (shortfall <= 0.0) continue;
        cost += kClearanceWeight * kClearanceWeight * shortfall * shortfall;
        if (!jac) continue;
        for (int a = 0; a < unknowns; ++a) Jp.col(a) = V.col(a) + W.col(a).cross(p) - Z.col(a);
        row.noalias() = -kClearanceWeight * (grad.transpose() * Jp);
        H.noalias() += row.transpose() * row;
        g.noalias() += row.transpose() * (kClearanceWeight * shortfall);
      }
    }
    return cost;
  }

  struct Search {
    VectorX u;
    double position_error = 0, angle_error = 0;
    int iterations = 0;
  };

  /// Damped least squares from u towards nozzle goal `goal` with the tool z along `z_goal`, with
  /// the soft clearance term; the tip's joints split evenly plus `split`.
  Search search(VectorX u, const Vector3& goal, const Vector3& z_goal, const VectorX* split = nullptr) const {
    Pose P;
    const double w = options.orientation_weight;
    MatrixX H(unknowns, unknowns);
    VectorX g(unknowns);
    Vector6d e;
    Matrix6X J(6, unknowns);
    auto evaluate = [&](const VectorX& uu, bool jac) {
      pose(uu, jac, P, split);
      const Vector3 z = P.X_WT.linear().col(2);
      e.head<3>() = P.X_WT.translation() + tool.nozzle_offset * z - goal;
      e.tail<3>() = w * (z - z_goal);
      if (jac) {
        J.topRows<3>() = P.J.topRows<3>() - tool.nozzle_offset * skew(z) * P.J.bottomRows<3>();
        J.bottomRows<3>() = -w * skew(z) * P.J.bottomRows<3>();
        H.noalias() = J.transpose() * J;
        g.noalias() = J.transpose() * e;
      }
      return e.squaredNorm() + (with_penalty ? clearance_penalty(jac, H, g) : 0.0);
    };
    Search s;
    u = u.cwiseMax(lo).cwiseMin(hi);
    double cost = evaluate(u, true);
    MatrixX H_u = H;
    VectorX g_u = g;
    double lambda = options.damping;
    int stalls = 0;
    std::vector<int> free(unknowns);
    // Converged far inside the tolerances: 1 µm and 2e-5 rad.
    constexpr double kDone = 1e-12;
    for (int it = 0; it < options.max_iterations && cost > kDone; ++it) {
      ++s.iterations;
      // Active bounds: a number on a bound whose descent direction points out of the box is held.
      int nf = 0;
      for (int a = 0; a < unknowns; ++a) {
        const bool at_lo = u[a] <= lo[a] + 1e-12 && g_u[a] > 0;
        const bool at_hi = u[a] >= hi[a] - 1e-12 && g_u[a] < 0;
        if (!(at_lo || at_hi)) free[nf++] = a;
      }
      if (nf == 0) break;
      Eigen::MatrixXd A(nf, nf);
      Eigen::VectorXd b(nf);
      for (int i = 0; i < nf; ++i) {
        b[i] = -g_u[free[i]];
        for (int k = 0; k < nf; ++k) A(i, k) = H_u(free[i], free[k]);
        A(i, i) += lambda;
      }
      const Eigen::VectorXd d = A.ldlt().solve(b);
      VectorX u_new = u;
      for (int i = 0; i < nf; ++i) u_new[free[i]] += d[i];
      u_new = u_new.cwiseMax(lo).cwiseMin(hi);
      const double cost_new = evaluate(u_new, true);
      if (cost_new < cost) {
        const double moved = (u_new - u).cwiseAbs().maxCoeff();
        stalls = cost - cost_new < 1e-6 * cost ? stalls + 1 : 0;
        u = u_new;
        cost = cost_new;
        H_u = H;
        g_u = g;
        lambda = std::max(lambda / 3, 1e-9);
        if (moved < 1e-12 || stalls >= 3) break;
      } else {
        lambda *= 5;
        if (lambda > 1e3) break;
      }
    }
    pose(u, false, P, split);
    const Vector3 z = P.X_WT.linear().col(2);
    s.u = u;
    s.position_error = (P.X_WT.translation() + tool.nozzle_offset * z - goal).norm();
    s.angle_error = std::acos(std::clamp(z.dot(z_goal.normalized()), -1.0, 1.0));
    return s;
  }

  bool within(double position_error, double angle_error) const {
    return position_error <= options.position_tolerance && angle_error <= options.angle_tolerance;
  }

  /// The starts, in order: a neighbour's configuration (if any), the body's tip entries, the
  /// structured S-shapes, then Halton points over the box; `count` of them.
  std::vector<VectorX> starts(int count, const kinematics::SectionConfiguration* near) const {
    std::vector<VectorX> out;
    if (near) out.push_back(unknowns_of(*near));
    out.push_back(unknowns_of(body));
    for (const auto& shape : kShapeStarts) out.push_back(shape_numbers(shape, tip_dofs).cwiseMax(lo).cwiseMin(hi));
    const std::vector<int> bases = first_primes(unknowns);
    for (int h = 1; static_cast<int>(out.size()) < count; ++h) {
      VectorX u(unknowns);
      for (int a = 0; a < unknowns; ++a) u[a] = lo[a] + radical_inverse(h, bases[a]) * (hi[a] - lo[a]);
      out.push_back(u);
    }
    out.resize(std::min<size_t>(out.size(), static_cast<size_t>(count)));
    return out;
  }
};

ReachSolver::ReachSolver(const InsertionPlanner& planner, double feed, const kinematics::SectionConfiguration& body,
                         const ToolGeometry& tool, ReachOptions options)
    : ReachSolver(planner.mount(), planner.scene().combustor, planner.checker(), feed, body, tool, std::move(options)) {}

ReachSolver::ReachSolver(const FeedMount& mount, const Combustor& combustor, const DistanceChecker& checker,
                         double feed, const kinematics::SectionConfiguration& body, const ToolGeometry& tool,
                         ReachOptions options)
    : impl_(std::make_unique<Impl>(mount, combustor, checker, feed, body, tool, std::move(options))) {
  Impl& m = *impl_;
  m.options.validate();
  const model::RobotModel& model = m.model;
  if (static_cast<int>(body.size()) != model.section_count())
    throw InvalidArgument(fmt::format("reach: the body configuration has {} sections, the robot {}", body.size(),
                                      model.section_count()));
  // The configuration numbers of `body`; the tip sections' are the unknowns, in the robot's order.
  m.x_body = kinematics::configuration_numbers(model, body);
  const int first_section = first_tip_section(model, m.options.tip_sections);
  for (int s = 0; s < first_section; ++s) m.first_number += model.sections()[s].dof;
  for (int s = first_section; s < model.section_count(); ++s) m.tip_dofs.push_back(model.sections()[s].dof);
  m.unknowns = model.dof() - m.first_number;
  m.first_joint = model.sections()[first_section].first_joint;
  const int c0 = model.joints()[m.first_joint].coordinate;
  const int nc = model.coordinate_count() - c0;
  // ∂q/∂u from the even split (linear): probe each unknown.
  const VectorX q0 = m.split_map.joints(VectorX::Zero(model.dof()));
  m.coord_var.assign(nc, -1);
  m.coord_factor.assign(nc, 0.0);
  m.lo.setConstant(m.unknowns, -1e9);
  m.hi.setConstant(m.unknowns, 1e9);
  for (int a = 0; a < m.unknowns; ++a) {
    VectorX x = VectorX::Zero(model.dof());
    x[m.first_number + a] = 1.0;
    const VectorX dq = m.split_map.joints(x) - q0;
    for (int c = 0; c < model.coordinate_count(); ++c) {
      if (dq[c] == 0.0) continue;
      SLENDER_DEMAND(c >= c0 && m.coord_var[c - c0] < 0, "reach: a coordinate moved by two unknowns or by the body");
      m.coord_var[c - c0] = a;
      m.coord_factor[c - c0] = dq[c];
      for (const model::Joint& j : model.joints()) {
        if (c < j.coordinate || c >= j.coordinate + j.dof) continue;
        // A joint without limits (a continuous backbone's) is boxed at ±π: the box is also where
        // the Halton starts are drawn, and a joint bent further would fold its segment through itself.
        const int k = c - j.coordinate;
        const double b1 = std::max(j.lower_of(k), -units::kPi) / dq[c], b2 = std::min(j.upper_of(k), units::kPi) / dq[c];
        // A hair inside the interlocks, so that the even split never passes one by rounding.
        m.lo[a] = std::max(m.lo[a], std::min(b1, b2) + 1e-9);
        m.hi[a] = std::min(m.hi[a], std::max(b1, b2) - 1e-9);
      }
    }
    if (!(m.lo[a] < m.hi[a]))
      throw InvalidArgument(fmt::format("reach: tip section {} cannot bend (its joints have no range between their "
                                        "interlocks), so it cannot place the tool",
                                        model.sections()[m.split_map.section[m.first_number + a]].name));
  }
  m.with_penalty = m.options.with_clearance;
  m.round_statics = m.options.statics;
  m.round_statics.residual_tolerance = std::max(m.options.statics.residual_tolerance, kRoundResidual);
  m.round_statics.constraint_tolerance = std::max(m.options.statics.constraint_tolerance, kRoundConstraint);
  m.polish = m.round_statics.residual_tolerance > m.options.statics.residual_tolerance ||
             m.round_statics.constraint_tolerance > m.options.statics.constraint_tolerance;
  for (int s = first_section; s < model.section_count(); ++s) {
    const auto& disk = model.sections()[s].disk;
    m.disk_reach = std::max(m.disk_reach, std::hypot(0.5 * disk.outer_diameter, 0.5 * disk.thickness));
  }
  m.frames.resize(model.joint_count() - m.first_joint + 1);
  m.steps.resize(model.joint_count() - m.first_joint);
  // The body's shape: its statics split under the tool's load (solved once), else the even split.
  m.q_fixed = kinematics::joints_from_sections(model, body);
  if (m.options.with_statics) {
    statics::Load load;
    load.payload_mass = tool.mass;
    m.site = statics::solve_inverse(model, body, load,
                                    statics::uniform_directions(model, statics::FrictionDirection::Pulling),
                                    m.options.statics, nullptr, &m.workspace);
    m.has_site = m.site.is_converged();
    if (m.has_site) m.q_fixed.head(c0) = m.site.joint_angles.head(c0);
  }
  kinematics::KinematicsResult kin;
  kinematics::forward(model, m.q_fixed, kin);
  m.X_W_first = mount.to_W(kin.X_WD[m.first_joint], feed);
}

ReachSolver::~ReachSolver() = default;

const statics::StaticsResult& ReachSolver::site_statics() const { return impl_->site; }

ReachResult ReachSolver::solve(const ReachTarget& target, const ReachResult* near) const {
  const Impl& m = *impl_;
  const model::RobotModel& model = m.model;
  const ReachOptions& o = m.options;
  const Vector3 n = target.normal_W.normalized();
  const Vector3 goal = target.point_W + m.tool.stand_off * n;
  const Vector3 z_goal = -n;
  statics::Load load;
  load.payload_mass = m.tool.mass;
  const auto directions = statics::uniform_directions(model, statics::FrictionDirection::Pulling);

  // The best outcome so far: a success ends the search; else the highest status rank, then the least error.
  ReachResult best;
  int best_rank = -1;
  double best_score = std::numeric_limits<double>::infinity();
  auto rank_of = [](ReachStatus s) {
    switch (s) {
      case ReachStatus::Reached: return 3;
      case ReachStatus::NotHeld: return 2;
      case ReachStatus::Collision: return 1;
      case ReachStatus::OutOfReach: return 0;
    }
    return 0;
  };
  int iterations = 0, solves = 0, statics_iterations = 0;
  const std::vector<VectorX> starts = m.starts(o.max_starts, near ? &near->configuration : nullptr);
  const statics::StaticsResult* warm_default = near && near->has_statics && near->statics.is_converged()
                                                   ? &near->statics
                                                   : (m.has_site ? &m.site : nullptr);
  int tried = 0;
  for (int i = 0; i < static_cast<int>(starts.size()); ++i) {
    ++tried;
    ReachResult r;
    const int tip_coordinates = model.coordinate_count() - model.joints()[m.first_joint].coordinate;
    VectorX split = VectorX::Zero(tip_coordinates);
    // From a loaded neighbour, its statics' split of the tip is the first guess of this one's.
    if (i == 0 && near && near->has_statics && near->statics.is_converged() && o.with_statics)
      split = near->statics.joint_angles.tail(tip_coordinates) -
              m.coordinates(m.unknowns_of(near->configuration)).tail(tip_coordinates);
    Impl::Search s = m.search(starts[i], goal, z_goal, &split);
    iterations += s.iterations;
    // The pose judged: the loaded one of the last round whose statics converged, else the search's.
    Impl::Pose P;
    m.pose(s.u, false, P, &split);
    r.configuration = m.configuration_of(s.u);
    Isometry3 X_WT = P.X_WT;
    VectorX q_arm = m.coordinates(s.u, &split);
    const statics::StaticsResult* warm = warm_default;
    auto solve_statics = [&](const kinematics::SectionConfiguration& config, const statics::StaticsResult* start,
                             const statics::Options& options) {
      statics::StaticsResult st;
      if (auto beyond = kinematics::first_beyond_limit(model, config)) {
        // A shape whose even split passes an interlock has no statics.
        st.status = statics::Status::Infeasible;
        st.message = beyond->message;
      } else {
        // (A warm start that stalls falls back on the even split inside the solver.)
        st = statics::solve_inverse(model, config, load, directions, options, start, &m.workspace);
      }
      ++solves;
      statics_iterations += st.iterations;
      return st;
    };
    for (int round = 0; o.with_statics && m.within(s.position_error, s.angle_error); ++round) {
      const auto config = m.configuration_of(s.u);
      statics::StaticsResult st = solve_statics(config, warm, m.round_statics);
      bool last_round = false;
      for (int pass = 0; pass < 2; ++pass) {
        if (!st.is_converged()) {
          // The first round's shape puts the even split on the goal: "reached, not held". A later
          // round's (searched on a split) keeps the last loaded pose.
          if (round == 0) r.statics = std::move(st), r.has_statics = true;
          last_round = true;
          break;
        }
        m.pose(s.u, false, P);
        r.configuration = config;
        r.statics = std::move(st);
        r.has_statics = true;
        warm = &r.statics;
        X_WT = m.mount.to_W(r.statics.X_WT, m.feed);
        q_arm = r.statics.joint_angles;
        const Vector3 z_s = X_WT.linear().col(2), z_k = P.X_WT.linear().col(2);
        const Vector3 p_s = X_WT.translation() + m.tool.nozzle_offset * z_s;
        const Vector3 p_k = P.X_WT.translation() + m.tool.nozzle_offset * z_k;
        r.statics_offset = (p_s - p_k).norm();
        if (pass == 1) break;  // the polished solution is the answer
        // Done when well inside the tolerances (judged below against the full ones), or out of rounds.
        const double pe = (p_s - goal).norm();
        const double ae = std::acos(std::clamp(z_s.dot(z_goal), -1.0, 1.0));
        if (!((pe <= 0.5 * o.position_tolerance && ae <= 0.5 * o.angle_tolerance) || round >= o.max_corrections)) break;
        last_round = true;
        if (!m.polish) break;
        // The rounds solve the statics to kRoundResidual; the verdict's to the options' tolerances.
        st = solve_statics(config, &r.statics, o.statics);
      }
      if (last_round) break;
      // Search again on the statics' split of the tip (its deviation from the even split kept), so
      // that the search's kinematics matches the loaded arm at this shape.
      split = q_arm.tail(split.size()) - m.coordinates(s.u).tail(split.size());
      s = m.search(s.u, goal, z_goal, &split);
      iterations += s.iterations;
    }
    r.X_WT = X_WT;
    r.p_nozzle_W = X_WT.translation() + m.tool.nozzle_offset * X_WT.linear().col(2);
    r.position_error = (r.p_nozzle_W - goal).norm();
    r.angle_error = std::acos(std::clamp(X_WT.linear().col(2).dot(z_goal), -1.0, 1.0));
    const bool loaded = r.has_statics && r.statics.is_converged();
    r.reached = m.within(r.position_error, r.angle_error);
    if (r.has_statics && !loaded) r.reached = true;  // the even split on the goal, but no equilibrium
    r.held = !o.with_statics || (loaded && r.statics.status == statics::Status::Converged);
    if (loaded) {
      int kmax = 0;
      r.statics.tensions.maxCoeff(&kmax);
      r.peak_tension = r.statics.tensions[kmax];
      r.peak_cable = model.cables()[kmax].name;
    }
    r.clear = true;
    if (o.with_clearance && r.reached) {
      r.clearance = m.checker.clearance(m.mount.disk_frames(m.feed, q_arm));
      r.clear = r.clearance->distance >= o.min_clearance;
    }
    if (r.reached && r.held && r.clear) r.status = ReachStatus::Reached;
    else if (r.reached && !r.held) r.status = ReachStatus::NotHeld;
    else if (r.reached) r.status = ReachStatus::Collision;
    else r.status = ReachStatus::OutOfReach;
    const int rank = rank_of(r.status);
    const double score = r.position_error + o.orientation_weight * r.angle_error;
    if (rank > best_rank || (rank == best_rank && score < best_score)) {
      best = std::move(r);
      best_rank = rank;
      best_score = score;
    }
    if (best_rank == 3) break;
  }
  best.starts = tried;
  best.iterations = iterations;
  best.statics_solves = solves;
  best.statics_iterations = statics_iterations;
  const double mm = units::m_to_mm(1.0);
  switch (best.status) {
    case ReachStatus::Reached: break;
    case ReachStatus::OutOfReach:
      best.message = fmt::format("out of reach: the nearest pose ({} starts) leaves the nozzle {:.1f} mm from its goal "
                                 "and {:.1f}° off the normal{}",
                                 tried, mm * best.position_error, units::rad_to_deg(best.angle_error),
                                 best.has_statics && best.statics.is_converged() ? " under load" : "");
      break;
    case ReachStatus::NotHeld:
      best.message = fmt::format("reached, but not held: {}", best.statics.brief_report());
      break;
    case ReachStatus::Collision:
      // (A collision is a clearance measured below min_clearance.)
      best.message = fmt::format("reached only through a collision: {} is {:.1f} mm {} the {}", best.clearance->robot_part(),
                                 mm * std::abs(best.clearance->distance),
                                 best.clearance->distance < 0 ? "into" : "from", best.clearance->surface);
      break;
  }
  return best;
}

ReachResult reach(const InsertionPlanner& planner, double feed, const kinematics::SectionConfiguration& body,
                  const ReachTarget& target, const ToolGeometry& tool, const ReachOptions& options) {
  return ReachSolver(planner, feed, body, tool, options).solve(target);
}

std::vector<ReachTarget> liner_patch(const Scene& scene, const Vector3& p_W, double size, int n, double offset,
                                     const Vector3& heading_W) {
  if (n < 1) throw InvalidArgument("liner_patch: at least one point a side");
  if (!(size >= 0.0)) throw InvalidArgument("liner_patch: the size must not be negative");
  const Combustor& c = scene.combustor;
  const Vector3& a = c.axis_direction_W;
  const Vector3 w = p_W - c.axis_point_W;
  const double x0 = a.dot(w);
  const Vector3 radial = (w - x0 * a).normalized();
  Vector3 tangential = a.cross(radial);
  if (heading_W.dot(tangential) < 0) tangential = -tangential;
  const double R = c.outer_radius();
  std::vector<ReachTarget> targets;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double u = n == 1 ? 0.0 : size * (static_cast<double>(i) / (n - 1) - 0.5);  // axial
      const double v = n == 1 ? 0.0 : size * (static_cast<double>(j) / (n - 1) - 0.5);  // circumferential
      const double phi = (offset + v) / R;
      const Vector3 dir = std::cos(phi) * radial + std::sin(phi) * tangential;
      ReachTarget t;
      t.point_W = c.axis_point_W + (x0 + u) * a + R * dir;
      t.normal_W = -dir;
      targets.push_back(t);
    }
  }
  return targets;
}

}  // namespace slender::planning
