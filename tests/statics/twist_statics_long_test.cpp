// The equilibrium of a bent robot with a twisting backbone under an out-of-plane tip force,
// against an independent minimisation of its potential energy (issue 17). A `long` test: its
// finite-difference Newton takes seconds in Release and minutes under the sanitizers.
#include <cmath>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "slender/kinematics/cable_kinematics.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/kinematics/forward_kinematics.hpp"
#include "slender/statics/solvers.hpp"
#include "twist_test_support.hpp"

namespace slender::statics {
namespace {

using test::frictionless;
using test::tdcr_robot;
using test::tight;
using test::torsion_rigid;

/// V(q) = ½ Σ K_c q_c² + Σ T_k ΔL_k(q) − F·p_T(q): the potential energy of the frictionless robot
/// under fixed tensions T and a fixed tip force F (the cables' and the force's work).
double potential_energy(const model::RobotModel& model, const VectorX& q, const VectorX& T, const Vector3& F) {
  double elastic = 0.0;
  for (int c = 0; c < model.coordinate_count(); ++c) {
    const model::Joint& j = model.joints()[model.joint_of_coordinate(c)];
    elastic += 0.5 * j.stiffness_of(model.index_in_joint(c)) * q[c] * q[c];
  }
  return elastic + T.dot(kinematics::cable_length_changes(model, q)) -
         F.dot(kinematics::forward(model, q).X_WT.translation());
}

/// The minimiser of V by Newton's method on central differences of V alone (gradient h = 1e-6,
/// Hessian from differences of that gradient, h = 1e-4): nothing of the statics' own derivatives.
VectorX minimise_energy(const model::RobotModel& model, const VectorX& T, const Vector3& F, VectorX q) {
  const int n = model.coordinate_count();
  auto gradient = [&](const VectorX& x) {
    VectorX g(n);
    const double h = 1e-6;
    for (int c = 0; c < n; ++c) {
      VectorX xp = x, xm = x;
      xp[c] += h;
      xm[c] -= h;
      g[c] = (potential_energy(model, xp, T, F) - potential_energy(model, xm, T, F)) / (2 * h);
    }
    return g;
  };
  MatrixX H(n, n);
  bool fresh_hessian = true;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const VectorX g = gradient(q);
    if (fresh_hessian) {
      const double h = 1e-4;
      for (int c = 0; c < n; ++c) {
        VectorX xp = q, xm = q;
        xp[c] += h;
        xm[c] -= h;
        H.col(c) = (gradient(xp) - gradient(xm)) / (2 * h);
      }
      H = 0.5 * (H + H.transpose()).eval();
    }
    VectorX step = -H.ldlt().solve(g);
    // Far from the minimum, no step of more than 0.1 rad in any coordinate.
    const double largest = step.cwiseAbs().maxCoeff();
    if (largest > 0.1) step *= 0.1 / largest;
    q += step;
    // Near the minimum the Hessian hardly changes: keep it (the iteration converges all the same).
    fresh_hessian = largest > 1e-6;
    if (largest < 1e-13) break;
  }
  return q;
}

TEST(TwistStatics, ABentRobotsTipUnderAnOutOfPlaneForceMovesAsTheEnergysMinimiserDoes) {
  const auto& model = tdcr_robot();
  // Segment 1 bent towards +y, segment 2 towards −30°: a spatial shape.
  VectorX T = VectorX::Zero(model.cable_count());
  T[model.find_cable("seg1t0")] = 2.0;
  T[model.find_cable("seg2t1")] = 1.0;
  const Vector3 F(0.05, 0.0, 0.0);  // out of segment 1's bending plane (y–z)
  Load unloaded, loaded;
  loaded.tool_force_W = F;
  const VectorX q0 = VectorX::Zero(model.coordinate_count());
  const auto r0 = solve_forward_tension(model, T, unloaded, frictionless(model), q0, tight());
  const auto r1 = solve_forward_tension(model, T, loaded, frictionless(model), r0.joint_angles, tight());
  ASSERT_TRUE(r0.is_converged()) << r0.message;
  ASSERT_TRUE(r1.is_converged()) << r1.message;

  const VectorX e0 = minimise_energy(model, T, Vector3::Zero(), q0);
  const VectorX e1 = minimise_energy(model, T, F, e0);
  const Vector3 tip_statics = r1.X_WT.translation() - r0.X_WT.translation();
  const Vector3 tip_energy =
      kinematics::forward(model, e1).X_WT.translation() - kinematics::forward(model, e0).X_WT.translation();
  EXPECT_GT(tip_statics.norm(), 1e-3);  // a real deflection: millimetres
  EXPECT_NEAR((tip_statics - tip_energy).norm(), 0.0, 1e-9);
  EXPECT_NEAR((r1.joint_angles - e1).cwiseAbs().maxCoeff(), 0.0, 1e-8);
  // The force twists the backbone, and the twist moves the tip.
  EXPECT_GT(std::abs(kinematics::section_twist(model, r1.joint_angles, 0) -
                     kinematics::section_twist(model, r0.joint_angles, 0)),
            1e-3);
  const auto rigid = torsion_rigid(model);
  const auto s0 = solve_forward_tension(rigid, T, unloaded, frictionless(rigid), VectorX::Zero(40), tight());
  const auto s1 = solve_forward_tension(rigid, T, loaded, frictionless(rigid), s0.joint_angles, tight());
  ASSERT_TRUE(s1.is_converged()) << s1.message;
  EXPECT_GT((tip_statics - (s1.X_WT.translation() - s0.X_WT.translation())).norm(), 1e-4);
}

}  // namespace
}  // namespace slender::statics
