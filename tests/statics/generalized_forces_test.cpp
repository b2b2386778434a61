#include "slender/statics/generalized_forces.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "slender/core/units.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/kinematics/forward_kinematics.hpp"
#include "slender/statics/friction.hpp"
#include "statics_test_support.hpp"

namespace slender::statics {
namespace {

using test::default_robot;
using test::tdcr_robot;
using test::total_Q;
using units::deg_to_rad;

VectorX random_inside(const model::RobotModel& model, std::mt19937& rng, double fraction = 0.9, double free_limit = 0.3) {
  VectorX q(model.coordinate_count());
  for (const auto& j : model.joints()) {
    const double lo = std::isfinite(j.lower) ? j.lower : -free_limit, hi = std::isfinite(j.upper) ? j.upper : free_limit;
    std::uniform_real_distribution<double> u(fraction * lo, fraction * hi);
    for (int k = 0; k < j.dof; ++k) q[j.coordinate + k] = u(rng);
  }
  return q;
}

std::vector<FrictionDirection> mixed_directions(const model::RobotModel& model) {
  std::vector<FrictionDirection> d;
  for (int k = 0; k < model.cable_count(); ++k) d.push_back(static_cast<FrictionDirection>(k % 3));
  return d;
}


void expect_jacobians_match(const model::RobotModel& model, const VectorX& q, const Load& load) {
  const auto dirs = mixed_directions(model);
  VectorX T(model.cable_count());
  for (int k = 0; k < T.size(); ++k) T[k] = 5.0 + 3.0 * k;
  ConfigurationTerms t;
  evaluate_terms(model, q, load, direction_mask(dirs), true, t);
  MatrixX dQ = t.dQ_passive;
  add_cable_force_jacobian(model, t, T, dirs, dQ);
  MatrixX dQ_dT;
  cable_force_tension_jacobian(model, t, dirs, dQ_dT);
  const double h = 1e-6;
  double worst = 0, scale = 0;
  for (int d = 0; d < q.size(); ++d) {
    VectorX qp = q, qm = q;
    qp[d] += h;
    qm[d] -= h;
    const VectorX col = (total_Q(model, qp, T, load, dirs) - total_Q(model, qm, T, load, dirs)) / (2 * h);
    worst = std::max(worst, (dQ.col(d) - col).cwiseAbs().maxCoeff());
    scale = std::max(scale, col.cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-6 * std::max(1.0, scale)) << "∂Q/∂q against central differences";
  for (int k = 0; k < T.size(); ++k) {
    VectorX Tp = T, Tm = T;
    Tp[k] += 1e-3;
    Tm[k] -= 1e-3;
    const VectorX col = (total_Q(model, q, Tp, load, dirs) - total_Q(model, q, Tm, load, dirs)) / 2e-3;
    EXPECT_LT((dQ_dT.col(k) - col).cwiseAbs().maxCoeff(), 1e-9) << "∂Q/∂T of cable " << k;
  }
}

TEST(GeneralizedForces, JacobiansMatchFiniteDifferencesOnTheDefaultRobot) {
  std::mt19937 rng(5);
  Load load;
  load.payload_mass = 0.125;
  load.tool_force_W = Vector3(0.3, -0.2, 0.5);
  load.tool_moment_W = Vector3(0.01, 0.02, -0.015);
  for (int trial = 0; trial < 2; ++trial) expect_jacobians_match(default_robot(), random_inside(default_robot(), rng), load);
}

/// The default robot with NiTi rods over their free length (the pitch less the disk's thickness)
/// and on their plateau (σ_p = 450 MPa): model-notes §7.
model::RobotModel rods_robot() {
  return test::variant([](model::RobotDescription& d) {
    for (auto& s : d.sections) {
      s.backbone.free_length = s.length / s.joint_count - s.disk.thickness;
      s.backbone.plateau_stress = 450e6;
    }
  });
}

TEST(RodLaw, SlopeAtZeroIsNEIOverTheFreeLengthAndTheMomentSaturatesAtNMp) {
  const auto model = rods_robot();
  for (const model::Joint& j : model.joints()) {
    const auto& b = model.description().sections[j.section].backbone;
    const auto& sd = model.description().sections[j.section];
    const double I1 = units::kPi * std::pow(b.rod_diameter, 4) / 64, Mp = b.plateau_stress * std::pow(b.rod_diameter, 3) / 6;
    const double free_length = sd.length / sd.joint_count - sd.disk.thickness;
    EXPECT_NEAR(j.elastic_slope(0, 0.0), b.rod_count * b.youngs_modulus * I1 / free_length, 1e-12);
    EXPECT_NEAR(j.moment_limit, b.rod_count * Mp, 1e-15);
    // Far on the plateau (5 rad: a check of the law, not a pose) the moment is n·M_p, odd in θ; near 0 it is K·θ to second order.
    EXPECT_NEAR(j.elastic_moment(0, 5.0), b.rod_count * Mp, 1e-6 * b.rod_count * Mp);
    EXPECT_NEAR(j.elastic_moment(0, -5.0), -b.rod_count * Mp, 1e-6 * b.rod_count * Mp);
    EXPECT_NEAR(j.elastic_moment(0, 1e-5), j.stiffness * 1e-5, 1e-12 * j.stiffness);
    // Its slope is its derivative.
    for (double x : {-0.2, -0.02, 0.0, 0.01, 0.15}) {
      const double h = 1e-6;
      EXPECT_NEAR(j.elastic_slope(0, x), (j.elastic_moment(0, x + h) - j.elastic_moment(0, x - h)) / (2 * h),
                  1e-7 * j.stiffness);
    }
  }
  // Linear over the pitch (notes §3, the robot before issue 16).
  const model::Joint& linear = test::robot_with_rods_over_the_pitch().joints()[0];
  EXPECT_FALSE(std::isfinite(linear.moment_limit));
  EXPECT_DOUBLE_EQ(linear.elastic_moment(0, 0.3), linear.stiffness * 0.3);
  EXPECT_NEAR(model.joints()[0].stiffness / linear.stiffness, 6.875 / 3.875, 1e-9) << "the body: 6.875 mm pitch, 3 mm disks";
}

TEST(GeneralizedForces, JacobiansMatchFiniteDifferencesWithRodsOnTheirPlateau) {
  std::mt19937 rng(7);
  Load load;
  load.payload_mass = 0.125;
  for (int trial = 0; trial < 2; ++trial) expect_jacobians_match(rods_robot(), random_inside(rods_robot(), rng), load);
}

/// A channel along the base's axis, narrow enough that bent disks press on its wall.
Channel base_channel(const model::RobotModel& model, double length, double free_radius) {
  Channel c;
  c.entry_W = model.X_WB().translation() - 0.01 * model.X_WB().linear().col(2);
  c.direction_W = model.X_WB().linear().col(2);
  c.length = length;
  c.free_radius = free_radius;
  c.stiffness = 2e3;
  c.mouth_taper = 0.1;  // reaches over the disks past the mouth, so the fade's derivative is checked too
  return c;
}

TEST(GeneralizedForces, JacobiansMatchFiniteDifferencesWithDisksPressingOnAChannelWall) {
  std::mt19937 rng(7);
  const auto& model = default_robot();
  Load load;
  load.payload_mass = 0.125;
  load.channels.push_back(base_channel(model, 0.3, 0.002));
  for (int trial = 0; trial < 2; ++trial) {
    const VectorX q = random_inside(model, rng, 0.3);
    ConfigurationTerms t;
    evaluate_terms(model, q, load, direction_mask(mixed_directions(model)), false, t);
    ASSERT_GE(t.wall_contacts.size(), 3u) << "the test needs disks on the wall";
    expect_jacobians_match(model, q, load);
  }
}

TEST(GeneralizedForces, AChannelWallPushesADiskBackAlongItsRadiusWithItsStiffness) {
  Channel c;
  c.entry_W = Vector3(0, 0, 1);
  c.direction_W = Vector3(0, 0, -1);
  c.length = 0.04;
  c.free_radius = 0.001;
  c.stiffness = 1e4;
  c.saturation = 100.0;  // linear over these millimetres
  Matrix3 K;
  // 3 mm off the axis at 20 mm depth along +x: 2 mm into the wall, pushed back along −x by k·2 mm.
  const Vector3 f = c.force_on(Vector3(0.003, 0, 0.98), &K);
  EXPECT_NEAR(f.x(), -20.0, 1e-5);
  EXPECT_NEAR(f.y(), 0.0, 1e-12);
  EXPECT_NEAR(f.z(), 0.0, 1e-12);
  // Radially the full stiffness, tangentially the rotation of the push (k·depth/ρ), axially none.
  EXPECT_NEAR(K(0, 0), -1e4, 1e-2);
  EXPECT_NEAR(K(1, 1), -1e4 * 2.0 / 3.0, 1e-2);
  EXPECT_NEAR(K(2, 2), 0.0, 1e-9);
  // Largest at δ_s, and let go far out (not in the channel at all).
  c.saturation = 0.001;
  EXPECT_NEAR(c.force_on(Vector3(0.002, 0, 0.98)).x(), -10.0 * std::exp(-0.5), 1e-9);
  EXPECT_LT(c.force_on(Vector3(0.2, 0, 0.98)).norm(), 1e-9);
  c.saturation = 100.0;
  // Clear of the wall, before the entry or past the mouth: no force.
  EXPECT_TRUE(c.force_on(Vector3(0.0005, 0, 0.98)).isZero());
  EXPECT_TRUE(c.force_on(Vector3(0.003, 0, 1.001)).isZero());
  EXPECT_TRUE(c.force_on(Vector3(0.003, 0, 0.95)).isZero());
  // With a taper, half way through it half the push (the smoothstep's midpoint).
  c.mouth_taper = 0.01;
  EXPECT_NEAR(c.force_on(Vector3(0.003, 0, 0.955)).x(), -10.0, 1e-5);
  EXPECT_TRUE(c.force_on(Vector3(0.003, 0, 0.949)).isZero());
}

TEST(GeneralizedForces, JacobiansMatchFiniteDifferencesOnTheContinuousRobot) {
  std::mt19937 rng(6);
  Load load;
  load.tool_force_W = Vector3(0.1, 0.2, -0.3);
  load.tool_moment_W = Vector3(0.01, -0.02, 0.005);
  const auto model = test::variant([](model::RobotDescription& d) { d.gravity_W = Vector3(0, -9.81, 0); d.friction.coefficients = {0.1, 0.2, 0.0}; },
                                   tdcr_robot());
  expect_jacobians_match(model, random_inside(model, rng), load);
}

TEST(GeneralizedForces, StretchComplianceGradientMatchesFiniteDifferences) {
  const auto& model = default_robot();
  std::mt19937 rng(9);
  const VectorX q = random_inside(model, rng);
  const auto dirs = mixed_directions(model);
  ConfigurationTerms t;
  evaluate_terms(model, q, {}, direction_mask(dirs), true, t);
  for (int k : {0, 17, 28}) {
    VectorX g(model.coordinate_count());
    stretch_compliance_gradient(model, t, k, dirs[k], g);
    for (int d = 0; d < q.size(); d += 7) {
      VectorX qp = q, qm = q;
      qp[d] += 1e-6;
      qm[d] -= 1e-6;
      ConfigurationTerms tp, tm;
      evaluate_terms(model, qp, {}, direction_mask(dirs), false, tp);
      evaluate_terms(model, qm, {}, direction_mask(dirs), false, tm);
      const double fd = (stretch_compliance(model, tp, k, dirs[k]) - stretch_compliance(model, tm, k, dirs[k])) / 2e-6;
      EXPECT_NEAR(g[d], fd, 1e-12 + 1e-6 * std::abs(fd));
    }
  }
}

TEST(GeneralizedForces, GravityIsTheGradientOfPotentialEnergy) {
  // Virtual work: Q^gravity = ∂(Σ m g·p)/∂q, and the tool's payload adds its own weight.
  const auto model = test::variant([](model::RobotDescription& d) { d.gravity_W = Vector3(0.3, -4.0, -8.9); });
  std::mt19937 rng(10);
  const VectorX q = random_inside(model, rng);
  Load load;
  load.payload_mass = 0.09;
  auto potential = [&](const VectorX& qq) {
    const auto kin = kinematics::forward(model, qq);
    double V = -(load.payload_mass + model.tool_mass()) * model.gravity_W().dot(kin.X_WT.translation());
    for (int i = 0; i < model.joint_count(); ++i)
      V -= model.joints()[i].disk_mass * model.gravity_W().dot(kin.X_WD[i + 1].translation());
    return V;
  };
  ConfigurationTerms t;
  evaluate_terms(model, q, load, {false, false, true}, false, t);
  for (int c = 0; c < q.size(); c += 5) {
    VectorX qp = q, qm = q;
    qp[c] += 1e-6;
    qm[c] -= 1e-6;
    const double dV = (potential(qp) - potential(qm)) / 2e-6;
    const double elastic = -model.joints()[c].stiffness * q[c];
    EXPECT_NEAR(t.Q_passive[c] - elastic, -dV, 1e-9);
  }
}

// The paper's way (eq. 13–14): every piece is a straight chord between the hole points of two
// adjacent disks; the cable pulls each disk at its hole by T·(u_out − u_in) and the anchor disk
// by −T·u_last. Their virtual work through the frame kinematics gives the generalized forces.
VectorX paper_cable_forces(const model::RobotModel& model, const VectorX& q, const VectorX& T) {
  const auto kin = kinematics::forward(model, q, false);
  kinematics::JointTwists tw;
  kinematics::joint_twists(model, q, kin, tw);
  VectorX Q = VectorX::Zero(model.coordinate_count());
  for (int k = 0; k < model.cable_count(); ++k) {
    const auto& cable = model.cables()[k];
    std::vector<Vector3> hole_W;  // hole point on disk 0 .. anchor disk
    for (int i = 0; i <= cable.anchor_joint + 1; ++i) {
      const auto& h = cable.pieces[std::min(i, cable.anchor_joint)].hole_xy;
      hole_W.push_back(kin.X_WD[i] * Vector3(h.x(), h.y(), 0));
    }
    for (int i = 1; i <= cable.anchor_joint + 1; ++i) {
      const Vector3 u_in = (hole_W[i] - hole_W[i - 1]).normalized();
      const Vector3 u_out = i <= cable.anchor_joint ? (hole_W[i + 1] - hole_W[i]).normalized() : Vector3::Zero();
      const Vector3 f = T[k] * (u_out - u_in);
      // Every joint before disk i moves that hole point.
      for (int j = 0; j < i; ++j) {
        const auto& jt = model.joints()[j];
        for (int c = jt.coordinate; c < jt.coordinate + jt.dof; ++c) {
          const Vector3 dp = tw.v_W.col(c) + tw.w_W.col(c).cross(hole_W[i] - kin.X_WD[j + 1].translation());
          Q[c] += f.dot(dp);
        }
      }
    }
  }
  return Q;
}

TEST(GeneralizedForces, PaperForceSumsAgreeWithCableJacobianToTheArcHingeDifference) {
  // Frictionless and weightless: the cable term is −J_Lᵀ·T. The paper's chords follow the arc
  // kinematics while J_L follows the hinge of the gap formula; model-notes §2: the arc opens the
  // hinge's contact by about Δℓ·θ²/12, so per joint the two differ by about T·Δℓ·|θ|/6 (second
  // order in the lean); the test allows T·Δℓ·|θ|/4 + 1e-12.
  const auto model = test::variant([](model::RobotDescription& d) { test::no_gravity(d); test::no_friction(d); });
  std::mt19937 rng(21);
  const VectorX q = random_inside(model, rng, 0.5);
  VectorX T(model.cable_count());
  for (int k = 0; k < T.size(); ++k) T[k] = 10.0 + k;
  const VectorX paper = paper_cable_forces(model, q, T);
  ConfigurationTerms t;
  evaluate_terms(model, q, {}, {false, false, true}, false, t);
  const VectorX ours = -t.J_L.transpose() * T;
  for (int c = 0; c < q.size(); ++c) {
    const auto& j = model.joints()[c];
    double crossing_tension = 0;
    for (int k = 0; k < T.size(); ++k)
      if (model.cables()[k].anchor_joint >= c) crossing_tension += T[k];
    const double bound = crossing_tension * j.segment_length * std::abs(q[c]) / 4 + 1e-12;
    EXPECT_LT(std::abs(paper[c] - ours[c]), bound) << "coordinate " << c;
  }
  // One cable on the longest lever, its section on the interlock: the difference is the arc term
  // Δℓ·θ/6 against the lever d·cos(θ_s − θ/2)/cos θ_s, about 4 % (2 % of the gap change itself).
  VectorX q1 = VectorX::Zero(model.coordinate_count());
  for (int c = 0; c < 8; ++c) q1[c] = model.joints()[c].upper;
  VectorX T1 = VectorX::Zero(model.cable_count());
  T1[model.find_cable("s1+")] = 50;
  const VectorX paper1 = paper_cable_forces(model, q1, T1);
  ConfigurationTerms t1;
  evaluate_terms(model, q1, {}, {false, false, true}, false, t1);
  const VectorX ours1 = -t1.J_L.transpose() * T1;
  for (int c = 0; c < 8; ++c) EXPECT_NEAR(paper1[c] / ours1[c], 1.0, 0.05) << "joint " << c;
}

TEST(Friction, PlanarRatioMatchesTheClosedForm) {
  // In the plane: T_out = T_in·(1 ∓ μ sin a)/(1 ± μ sin b), leans a, b = θ/2 of each joint.
  const auto& model = default_robot();
  const double t1 = deg_to_rad(7), t2 = deg_to_rad(4);
  const double psi = (t1 + t2) / 2, mu = model.friction().mu(psi);
  const Eigen::Vector2d in(0, t1), out(0, t2);
  EXPECT_NEAR(turn_angle(in, out), psi, 1e-15);
  EXPECT_NEAR(tension_ratio(model.friction(), in, out, FrictionDirection::Pulling),
              (1 - mu * std::sin(t1 / 2)) / (1 + mu * std::sin(t2 / 2)), 1e-14);
  EXPECT_NEAR(tension_ratio(model.friction(), in, out, FrictionDirection::Releasing),
              (1 + mu * std::sin(t1 / 2)) / (1 - mu * std::sin(t2 / 2)), 1e-14);
  EXPECT_EQ(tension_ratio(model.friction(), in, out, FrictionDirection::None), 1.0);
  // A straight pass has no normal force: no friction.
  EXPECT_NEAR(tension_ratio(model.friction(), Eigen::Vector2d(0, -t1), Eigen::Vector2d(0, t1), FrictionDirection::Pulling), 1.0, 1e-15);
}

TEST(Friction, OutOfPlaneRatioSatisfiesTheFrictionLaw) {
  // (1 − x)² = μ(ψ)²·|x·A − B|² with the tip's alternating axes (y then x).
  const auto& model = default_robot();
  const Eigen::Vector2d in(deg_to_rad(10), 0), out(0, deg_to_rad(-6));
  const double mu = model.friction().mu(turn_angle(in, out));
  const Eigen::Vector2d A = piece_lean(out), B = -piece_lean(in);
  for (auto dir : {FrictionDirection::Pulling, FrictionDirection::Releasing}) {
    const double x = tension_ratio(model.friction(), in, out, dir);
    EXPECT_NEAR(std::abs(1 - x), mu * (x * A - B).norm(), 1e-14);
    EXPECT_EQ(x < 1, dir == FrictionDirection::Pulling);
  }
}

TEST(Friction, RatioGradientMatchesFiniteDifferences) {
  // The forward-mode gradient (∂x/∂β_in, ∂x/∂β_out) against central differences, in and out of the
  // plane; at a straight pass (a kink of the law) both give the symmetric derivative, 0.
  const auto& model = default_robot();
  const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> cases = {
      {{0, deg_to_rad(7)}, {0, deg_to_rad(4)}},
      {{deg_to_rad(10), 0}, {0, deg_to_rad(-6)}},
      {{deg_to_rad(-3), deg_to_rad(12)}, {deg_to_rad(8), deg_to_rad(2)}},
      {{0, 0}, {0, deg_to_rad(5)}},
      {{0, 0}, {0, 0}}};
  constexpr double h = 1e-7;
  for (auto dir : {FrictionDirection::Pulling, FrictionDirection::Releasing}) {
    for (const auto& [in, out] : cases) {
      Eigen::Vector4d g;
      const double x = tension_ratio(model.friction(), in, out, dir, g);
      EXPECT_DOUBLE_EQ(x, tension_ratio(model.friction(), in, out, dir));
      for (int a = 0; a < 4; ++a) {
        Eigen::Vector2d ip = in, im = in, op = out, om = out;
        (a < 2 ? ip[a] : op[a - 2]) += h;
        (a < 2 ? im[a] : om[a - 2]) -= h;
        const double fd =
            (tension_ratio(model.friction(), ip, op, dir) - tension_ratio(model.friction(), im, om, dir)) / (2 * h);
        EXPECT_NEAR(g[a], fd, 1e-7) << "component " << a << " at in " << in.transpose() << ", out " << out.transpose();
      }
    }
  }
}

}  // namespace
}  // namespace slender::statics
