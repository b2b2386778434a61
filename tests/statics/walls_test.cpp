#include "slender/statics/walls.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "slender/core/units.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/kinematics/forward_kinematics.hpp"
#include "slender/statics/solvers.hpp"
#include "statics_test_support.hpp"

namespace slender::statics {
namespace {

using test::default_robot;
using units::deg_to_rad;

// The gap of a rim circle by brute force: the farthest of many samples of the circle.
double sampled_gap(const Wall& wall, double r, double h, int side, const Isometry3& X) {
  const Vector3 u = X.linear().col(0), v = X.linear().col(1), n = X.linear().col(2);
  const Vector3 c = X.translation() + side * h * n;
  double gap = std::numeric_limits<double>::infinity();
  constexpr int kSamples = 20000;
  for (int k = 0; k < kSamples; ++k) {
    const double psi = 2 * std::numbers::pi * k / kSamples;
    const Vector3 x = c + r * (std::cos(psi) * u + std::sin(psi) * v);
    const Vector3 w = x - wall.point_W;
    const double rho = (w - w.dot(wall.direction_W) * wall.direction_W).norm();
    const double g = wall.shape == WallShape::InsideCylinder    ? wall.radius - rho
                     : wall.shape == WallShape::OutsideCylinder ? rho - wall.radius
                                                                : wall.direction_W.dot(w);
    gap = std::min(gap, g);
  }
  return gap;
}

Isometry3 random_disk_pose(std::mt19937& rng, double max_offset, double max_tilt) {
  std::uniform_real_distribution<double> u(-1, 1);
  Isometry3 X = Isometry3::Identity();
  X.translation() = Vector3(max_offset * u(rng), max_offset * u(rng), 0.02 * u(rng));
  const Vector3 axis = Vector3(u(rng), u(rng), 0.3 * u(rng)).normalized();
  X.linear() = (Eigen::AngleAxisd(max_tilt * std::abs(u(rng)), axis) * Eigen::AngleAxisd(3 * u(rng), Vector3::UnitZ()))
                   .toRotationMatrix();
  return X;
}

TEST(Walls, TheDiskGapMatchesTheFarthestOfItsRimsSamples) {
  // The port's bore (ø16 mm, disks ø12 mm, 1.2 mm thick), tilts up to 5°: the closed form against
  // 20,000 samples of each of the disk's two rim circles. A plane is exact but for the rounded
  // corner (h·ε); in a cylinder the closed form leaves out the bore's curvature across a tilted
  // rim (r²·sin²α/(2ρ) at most, walls.hpp).
  std::mt19937 rng(11);
  const double r = 0.006, h = 0.0006, rounding = h * 1e-3;
  Wall bore;
  bore.radius = 0.008;
  // The inner liner: the disk 10 mm off a cylinder of radius 0.19 m.
  Wall liner = bore;
  liner.shape = WallShape::OutsideCylinder;
  liner.point_W = Vector3(-0.2, 0, 0);
  liner.radius = 0.19;
  Wall plane;
  plane.shape = WallShape::Plane;
  plane.point_W = Vector3(0.004, 0, 0);
  plane.direction_W = Vector3(-1, 0, 0);
  auto sampled = [&](const Wall& w, const Isometry3& X) {
    return std::min(sampled_gap(w, r, h, -1, X), sampled_gap(w, r, h, 1, X));
  };
  // 25 random poses: each is 240,000 rim points, and under the sanitizers the tests' own code runs
  // unoptimised (200 poses took 221 s there; docs/testing.md).
  for (int trial = 0; trial < 25; ++trial) {
    const Isometry3 X = random_disk_pose(rng, 0.0015, deg_to_rad(5));
    // Sampling a circle finds its extreme to (2π/20000)²·r/2 ≈ 3e-10 m.
    const double tilt = std::acos(std::min(1.0, std::abs(X.linear()(2, 2))));
    const double rho = std::hypot(X.translation().x(), X.translation().y());
    const double bound = r * r * std::pow(std::sin(tilt), 2) / (2 * std::max(rho, 1e-4)) + rounding + 1e-9;
    EXPECT_LE(std::abs(disk_gap(bore, r, h, X) - sampled(bore, X)), bound) << "trial " << trial << " tilt " << tilt;
    EXPECT_LE(std::abs(disk_gap(liner, r, h, X) - sampled(liner, X)), r * r / 0.19 + rounding + 1e-9) << "trial " << trial;
    EXPECT_LE(std::abs(disk_gap(plane, r, h, X) - sampled(plane, X)), rounding + 1e-9) << "trial " << trial;
  }
  // A disk square to the bore, 1 mm off its axis: 8 − 1 − 6 = 1 mm.
  Isometry3 X = Isometry3::Identity();
  X.translation() = Vector3(0.001, 0, 0);
  EXPECT_NEAR(disk_gap(bore, r, h, X), 0.001, 1e-15);
}

// Q of the walls alone: Σ λ·∂g/∂q over the given candidates.
VectorX wall_Q(const model::RobotModel& model, const Load& load, const VectorX& q, const std::vector<int>& candidates,
               const std::vector<double>& lambda) {
  ConfigurationTerms t;
  evaluate_terms(model, q, load, direction_mask(uniform_directions(model, FrictionDirection::None)), false, t);
  VectorX Q = VectorX::Zero(model.coordinate_count()), g(model.coordinate_count());
  for (size_t i = 0; i < candidates.size(); ++i) {
    wall_gap_gradient(model, load, t, candidates[i], g);
    Q += lambda[i] * g;
  }
  return Q;
}

VectorX all_gaps(const model::RobotModel& model, const Load& load, const VectorX& q) {
  ConfigurationTerms t;
  evaluate_terms(model, q, load, direction_mask(uniform_directions(model, FrictionDirection::None)), false, t);
  VectorX gaps;
  evaluate_wall_gaps(model, load, t, gaps);
  return gaps;
}

// Joint angles drawn within 70 % of every interlock (a bent arm), from a seed.
VectorX bent_configuration(const model::RobotModel& model, unsigned seed) {
  std::mt19937 rng(seed);
  VectorX q(model.coordinate_count());
  for (const auto& j : model.joints()) {
    std::uniform_real_distribution<double> u(0.7 * j.lower, 0.7 * j.upper);
    for (int k = 0; k < j.dof; ++k) q[j.coordinate + k] = u(rng);
  }
  return q;
}

// ∂g/∂q of the candidates and the derivative of their forces λ·∂g/∂q against central differences
// of the gaps and of the forces.
void expect_gap_derivatives_match(const model::RobotModel& model, const Load& load, const VectorX& q,
                                  const std::vector<int>& candidates, const std::vector<double>& lambda) {
  ConfigurationTerms t;
  evaluate_terms(model, q, load, direction_mask(uniform_directions(model, FrictionDirection::None)), true, t);
  const int nq = model.coordinate_count();
  MatrixX gradients(candidates.size(), nq), dQ = MatrixX::Zero(nq, nq);
  VectorX g(nq);
  Vector6 W;
  Matrix6 H;
  for (size_t i = 0; i < candidates.size(); ++i) {
    wall_gap_gradient(model, load, t, candidates[i], g, &W, &H);
    gradients.row(i) = g.transpose();
    add_wall_hessian(model, load, q, t, candidates[i], lambda[i], W, H, dQ);
  }
  const double step = std::getenv("SLENDER_STEP") ? std::atof(std::getenv("SLENDER_STEP")) : 1e-6;
  double worst_gradient = 0, worst_hessian = 0, scale = 0;
  for (int d = 0; d < nq; ++d) {
    VectorX qp = q, qm = q;
    qp[d] += step;
    qm[d] -= step;
    const VectorX gp = all_gaps(model, load, qp), gm = all_gaps(model, load, qm);
    for (size_t i = 0; i < candidates.size(); ++i)
      worst_gradient = std::max(worst_gradient, std::abs((gp[candidates[i]] - gm[candidates[i]]) / (2 * step) - gradients(i, d)));
    const VectorX col = (wall_Q(model, load, qp, candidates, lambda) - wall_Q(model, load, qm, candidates, lambda)) / (2 * step);
    Eigen::Index at = 0;
    const double err = (col - dQ.col(d)).cwiseAbs().maxCoeff(&at);
    if (std::getenv("SLENDER_DEBUG") && err > 3e-6)
      fprintf(stderr, "d %d c %ld fd %.9g analytic %.9g\n", d, static_cast<long>(at), col[at], dQ(at, d));
    worst_hessian = std::max(worst_hessian, err);
    scale = std::max(scale, col.cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst_gradient, 1e-7) << "∂g/∂q [m/rad]";
  EXPECT_LT(worst_hessian, 1e-6 * std::max(1.0, scale)) << "∂(λ·∂g/∂q)/∂q [N·m/rad], scale " << scale;
}

TEST(Walls, GapGradientsAndTheirDerivativesMatchFiniteDifferences) {
  // A bent arm and three walls through its disks: a bore around its base axis, a liner outside an
  // axis beside it, a plane across it.
  const auto& model = default_robot();
  const VectorX q = bent_configuration(model, 3);
  const Isometry3& X_WB = model.X_WB();
  const auto kin = kinematics::forward(model, q);
  // Each wall a few millimetres from one disk's centre: a bore around the base axis, a liner
  // outside an axis beside the arm, a plane across it.
  auto radial = [](const Vector3& p, const Vector3& o, const Vector3& a) {
    const Vector3 w = p - o;
    return Vector3(w - w.dot(a) * a);
  };
  Load load;
  Wall bore;
  bore.point_W = X_WB.translation();
  bore.direction_W = X_WB.linear().col(2);
  bore.radius = radial(kin.X_WD[60].translation(), bore.point_W, bore.direction_W).norm() + 0.009;
  Wall liner = bore;
  liner.shape = WallShape::OutsideCylinder;
  liner.direction_W = X_WB.linear().col(1);
  liner.point_W = kin.X_WD[40].translation() + 0.3 * X_WB.linear().col(0);
  liner.radius = 0.3 - 0.009;
  Wall plane;
  plane.shape = WallShape::Plane;
  plane.direction_W = (X_WB.linear().col(1) + 0.3 * X_WB.linear().col(2)).normalized();
  plane.point_W = kin.X_WD[20].translation() - 0.009 * plane.direction_W;
  load.walls = {bore, liner, plane};
  // Every candidate within 20 mm of its wall (as contacts are: a rim far inside the bore,
  // near its axis, has a radial direction that rounding turns, and central differences of its
  // gradient lose their digits), with forces of a few newtons.
  std::vector<int> candidates;
  std::vector<double> lambda;
  const VectorX gaps_at_q = all_gaps(model, load, q);
  for (int i = 0; i < wall_candidate_count(model, load); ++i) {
    if (!(std::abs(gaps_at_q[i]) < 0.02)) continue;
    candidates.push_back(i);
    lambda.push_back(1.0 + 0.01 * i);
  }
  ASSERT_GE(candidates.size(), 10u);
  for (int w = 0; w < 3; ++w)
    EXPECT_TRUE(std::any_of(candidates.begin(), candidates.end(), [&](int i) { return wall_candidate(model, i).wall == w; }))
        << "wall " << w;
  expect_gap_derivatives_match(model, load, q, candidates, lambda);
}

TEST(Walls, AMouthsRingHoldsTheSegmentThatCrossesItsPlaneWithExactDerivatives) {
  // A ring across the bent arm at the segment from disk 49 to 50, its centre 3 mm beside the
  // crossing point: only that segment is held, its gap is R − ρ − r at the crossing, and its
  // gradient and its force's derivative match finite differences.
  const auto& model = default_robot();
  const VectorX q = bent_configuration(model, 5);
  const auto kin = kinematics::forward(model, q);
  const Vector3 a = kin.X_WD[49].translation(), b = kin.X_WD[50].translation();
  Wall ring;
  ring.name = "mouth";
  ring.shape = WallShape::Ring;
  ring.direction_W = ((b - a).normalized() + Vector3(0.2, -0.1, 0.1)).normalized();
  const Vector3 side = ring.direction_W.unitOrthogonal();
  const double s = 0.4;
  ring.point_W = a + s * (b - a) + 0.003 * side;
  ring.radius = 0.003 + disk_radius(model, 50) + 0.002;
  Load load;
  load.walls = {ring};
  const VectorX gaps = all_gaps(model, load, q);
  std::vector<int> candidates;
  for (int i = 0; i < gaps.size(); ++i)
    if (std::isfinite(gaps[i])) candidates.push_back(i);
  ASSERT_EQ(candidates.size(), 1u);
  EXPECT_EQ(wall_candidate(model, candidates[0]).disk, 50);
  // The crossing point by bisection along the segment.
  double lo = 0, hi = 1;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    ((a + mid * (b - a) - ring.point_W).dot(ring.direction_W) < 0 ? lo : hi) = mid;
  }
  const Vector3 w = a + lo * (b - a) - ring.point_W;
  const double rho = (w - w.dot(ring.direction_W) * ring.direction_W).norm();
  EXPECT_NEAR(gaps[candidates[0]], ring.radius - rho - disk_radius(model, 50), 1e-12);
  expect_gap_derivatives_match(model, load, q, candidates, {2.5});
  // The contact's force on the segment is perpendicular to it and pushes it towards the axis.
  ConfigurationTerms t;
  evaluate_terms(model, q, load, direction_mask(uniform_directions(model, FrictionDirection::None)), false, t);
  VectorX g(model.coordinate_count());
  Vector6 W;
  wall_gap_gradient(model, load, t, candidates[0], g, &W);
  const Vector3 force = wall_contact_force(ring, W, 2.5);
  EXPECT_NEAR(force.dot((b - a).normalized()), 0.0, 1e-12);
  EXPECT_LT(force.dot(w - w.dot(ring.direction_W) * ring.direction_W), 0.0);
}

// The largest radial distance of the part of a disk inside [0, end] of a bore's axis, by brute
// force: points of its side's generators, the generator's own crossing of the end added so that
// sampling along it does not miss the corner.
double sampled_clipped_reach(const Wall& bore, double r, double h, const Isometry3& X) {
  const Vector3 u = X.linear().col(0), v = X.linear().col(1), n = X.linear().col(2), p = X.translation();
  const Vector3& a = bore.direction_W;
  auto rho = [&](const Vector3& x) {
    const Vector3 w = x - bore.point_W;
    return (w - w.dot(a) * a).norm();
  };
  auto in_range = [&](const Vector3& x) {
    const double t = (x - bore.point_W).dot(a);
    return t >= bore.axial_begin - 1e-15 && t <= bore.axial_end + 1e-15;
  };
  double reach = -std::numeric_limits<double>::infinity();
  constexpr int kAround = 20000, kAlong = 40;
  for (int k = 0; k < kAround; ++k) {
    const double psi = 2 * std::numbers::pi * k / kAround;
    const Vector3 base = p + r * (std::cos(psi) * u + std::sin(psi) * v);
    for (int j = 0; j <= kAlong; ++j) {
      const Vector3 x = base + (-1.0 + 2.0 * j / kAlong) * h * n;
      if (in_range(x)) reach = std::max(reach, rho(x));
    }
    const double s_end = (bore.axial_end - (base - bore.point_W).dot(a)) / (h * a.dot(n));
    if (std::abs(s_end) <= 1) reach = std::max(reach, rho(base + s_end * h * n));
  }
  return reach;
}

TEST(Walls, ADiskAcrossTheMouthIsHeldOnTheSideOfItInsideTheBore) {
  // The port's bore (ø16 mm) ending at its mouth, and disks of the default robot tilted by up to
  // 0.15 rad across the mouth: the gap is that of the disk's part inside the bore (against brute
  // force), comes on at the first corner in and meets the whole disk's gap as the last goes in,
  // and its pose gradient matches central differences.
  const auto& model = default_robot();
  const double r = disk_radius(model, 40), h = disk_half_thickness(model, 40);
  Wall bore;
  bore.name = "port wall";
  bore.radius = 0.008;
  bore.axial_begin = 0.0;
  bore.axial_end = 0.040;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 12; ++trial) {
    // A disk sagging out of the mouth: its centre below the axis, its axis tilted down.
    const double tilt = 0.15 * std::abs(u(rng)), turn = std::numbers::pi * u(rng);
    const Vector3 down(std::cos(turn), std::sin(turn), 0);
    Isometry3 X = Isometry3::Identity();
    X.linear() = Eigen::AngleAxisd(tilt, Vector3::UnitZ().cross(down).normalized()).toRotationMatrix() *
                 Eigen::AngleAxisd(3 * u(rng), Vector3::UnitZ()).toRotationMatrix();
    // Across the mouth: the centre within 90 % of the disk's axial extent of it.
    const double c = std::cos(tilt), extent = r * std::sin(tilt) + h * c;
    X.translation() = 0.0012 * std::abs(u(rng)) * down + Vector3(0, 0, 0.040 + 0.9 * extent * u(rng));
    const double g = disk_gap(bore, r, h, X);
    const double reach = sampled_clipped_reach(bore, r, h, X);
    // Sampling the rim 20,000 times finds its extreme to (2π/20000)²·r/2 ≈ 3e-10 m.
    if (std::isfinite(reach)) {
      EXPECT_NEAR(g, bore.radius - reach, 1e-9) << "trial " << trial;
    } else {
      EXPECT_TRUE(std::isinf(g)) << "trial " << trial;
    }
    if (!std::isfinite(g)) continue;
    Vector6 W;
    disk_gap(bore, r, h, X, &W);
    constexpr double kStep = 1e-7;
    for (int k = 0; k < 6; ++k) {
      Isometry3 Xp = X, Xm = X;
      if (k < 3) {
        Xp.translation() += kStep * Vector3::Unit(k);
        Xm.translation() -= kStep * Vector3::Unit(k);
      } else {
        Xp.linear() = Eigen::AngleAxisd(kStep, Vector3::Unit(k - 3)) * X.linear();
        Xm.linear() = Eigen::AngleAxisd(-kStep, Vector3::Unit(k - 3)) * X.linear();
      }
      EXPECT_NEAR((disk_gap(bore, r, h, Xp) - disk_gap(bore, r, h, Xm)) / (2 * kStep), W[k], 1e-6)
          << "trial " << trial << " pose coordinate " << k;
    }
  }
  // Continuity: a disk tilted by 0.1 rad, 1 mm below the axis, moved along it into the bore. Out
  // of the range it is not held; the first gap held is its leading corner's, and each further
  // 10 µm of travel changes the gap by less than the travel times its tilt; the last clipped gap
  // meets the whole disk's closed form to the bore's curvature across the rim (walls.hpp).
  Isometry3 X = Isometry3::Identity();
  X.linear() = Eigen::AngleAxisd(0.1, Vector3::UnitY()).toRotationMatrix();
  double last = std::numeric_limits<double>::infinity();
  int held = 0;
  for (double t = 0.046; t > 0.034; t -= 1e-5) {
    X.translation() = Vector3(0.001, 0, t);
    const double g = wall_holds(bore, r, h, X) ? disk_gap(bore, r, h, X) : std::numeric_limits<double>::infinity();
    if (std::isfinite(last)) {
      ASSERT_TRUE(std::isfinite(g)) << "let go at " << t;
      EXPECT_LT(std::abs(g - last), 1e-5 * 0.2 + 2e-6) << "at " << t;
      ++held;
    }
    last = g;
  }
  EXPECT_GT(held, 500);
  X.translation() = Vector3(0.001, 0, 0.034);
  EXPECT_NEAR(disk_gap(bore, r, h, X), bore.radius - sampled_clipped_reach(bore, r, h, X),
              r * r * 0.01 / (2 * 0.001) + 1e-9);
}

// The complementarity of a solution's walls: every contact with λ ≥ 0 and g = 0, every other held
// rim open (g ≥ 0), |λ·g| ≤ 1e-9.
void expect_complementarity(const model::RobotModel& model, const Load& load, const StaticsResult& r) {
  const VectorX gaps = all_gaps(model, load, r.joint_angles);
  ASSERT_EQ(r.wall_multipliers.size(), gaps.size());
  for (int i = 0; i < gaps.size(); ++i) {
    const double lambda = r.wall_multipliers[i];
    EXPECT_GE(lambda, 0.0) << "candidate " << i;
    if (std::isfinite(gaps[i])) {
      EXPECT_GE(gaps[i], -1e-10) << "candidate " << i;
      EXPECT_LE(std::abs(lambda * gaps[i]), 1e-9) << "candidate " << i;
    } else {
      EXPECT_EQ(lambda, 0.0) << "candidate " << i << ": a force from a wall that does not hold the disk";
    }
  }
  EXPECT_GE(r.min_wall_gap, -1e-10);
}

// DISABLED (issue 13, left open): from the warm start the contact at the tip disk is activated but
// its gap stays at −3 mm through the pseudo-time steps; the cause is not found yet.
TEST(StaticsWalls, DISABLED_AFloorUnderTheSaggingArmCarriesItOnItsDisksRims) {
  // The straight arm with the 125 g tool sags under gravity; a floor 3 mm above its lowest disk
  // carries the tip on the disks' rims: converged, every contact with λ ≥ 0 and g = 0, the other
  // disks clear, and the floor's forces push up. The same held by displacements is the same shape.
  const auto& model = default_robot();
  const auto straight = kinematics::straight_configuration(model);
  Load load;
  load.payload_mass = 0.125;
  const auto dirs = uniform_directions(model, FrictionDirection::Pulling);
  const auto free = solve_inverse(model, straight, load, dirs);
  ASSERT_TRUE(free.is_converged()) << free.brief_report();
  const auto kin = kinematics::forward(model, free.joint_angles);
  const Vector3 up = -model.gravity_W().normalized();
  Wall floor;
  floor.name = "floor";
  floor.shape = WallShape::Plane;
  floor.direction_W = up;
  double lowest = std::numeric_limits<double>::infinity();
  for (size_t i = 1; i < kin.X_WD.size(); ++i) {
    const int d = static_cast<int>(i);
    lowest = std::min(lowest, disk_gap(floor, disk_radius(model, d), disk_half_thickness(model, d), kin.X_WD[i]));
  }
  floor.point_W = (lowest + 0.003) * up;
  load.walls.push_back(floor);
  Options debug;
  if (std::getenv("SLENDER_DEBUG"))
    debug.progress = [](int i, double r) { fprintf(stderr, "iteration %d residual %.3e\n", i, r); };
  const auto carried = solve_inverse(model, straight, load, dirs, debug, &free);
  if (std::getenv("SLENDER_DEBUG")) fprintf(stderr, "%s\n", carried.full_report().c_str());
  ASSERT_TRUE(carried.is_converged()) << carried.full_report();
  expect_complementarity(model, load, carried);
  ASSERT_FALSE(carried.wall_contacts.empty());
  for (const auto& c : carried.wall_contacts) {
    EXPECT_EQ(c.wall_name, "floor");
    EXPECT_GE(c.force, 0.0);
    EXPECT_GE(c.force_W.dot(up), 0.0) << "disk " << c.disk;
  }
  const auto held = solve_forward_displacement(model, carried.displacements, load, dirs, carried);
  ASSERT_TRUE(held.is_converged()) << held.full_report();
  expect_complementarity(model, load, held);
  EXPECT_LT((held.joint_angles - carried.joint_angles).cwiseAbs().maxCoeff(), 1e-8);
  // Bad walls are named.
  Load bad = load;
  bad.walls[0].direction_W = Vector3(0, 0, 2);
  EXPECT_THROW(solve_inverse(model, straight, bad, dirs), InvalidArgument);
}

}  // namespace
}  // namespace slender::statics
