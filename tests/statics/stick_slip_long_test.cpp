// The hold of issue 14 on the default robot: six increments of the C-c arm (18 s in Release).
#include <cmath>
#include <iostream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "slender/kinematics/configuration.hpp"
#include "slender/statics/stick_slip.hpp"
#include "statics_test_support.hpp"

namespace slender::statics {
namespace {

using test::default_robot;

// The hold of the issue: from the C-c inverse's state (the shape reached by pulling), 45.4 g
// added in three increments and taken off in three, the motors fixed.
struct HoldRun {
  std::vector<StaticsResult> steps;
  double residual = 0.0;  // |Δp| of the tool between the start and the end [m]
  double worst_excess = -1e300;  // max over increments and holes of |f| − μF_N [N]
};

HoldRun hold_cycle(const model::RobotModel& model, const HoldFriction& friction) {
  const auto directions = uniform_directions(model, FrictionDirection::Pulling);
  const auto cc = kinematics::cc_configuration(model, 0.56414);
  const StaticsResult inverse = solve_inverse(model, cc, {}, directions);
  EXPECT_TRUE(inverse.is_converged()) << inverse.brief_report();
  HoldRun run;
  StaticsResult at = inverse;
  const double step = 0.0454 / 3;
  for (int i = 1; i <= 6; ++i) {
    Load load;
    load.payload_mass = step * (i <= 3 ? i : 6 - i);
    StaticsResult next = solve_hold(model, inverse.displacements, load, friction, at);
    EXPECT_TRUE(next.is_converged()) << "increment " << i << ": " << next.brief_report();
    if (!next.is_converged()) break;
    for (int k = 0; k < model.cable_count(); ++k) {
      for (const auto& h : hole_friction(model, next.joint_angles, next.friction_state, k))
        run.worst_excess = std::max(run.worst_excess, std::abs(h.force) - h.limit);
    }
    run.steps.push_back(next);
    at = std::move(next);
  }
  run.residual = (at.X_WT.translation() - inverse.X_WT.translation()).norm();
  return run;
}

TEST(StickSlipHold, AHeldCcArmLoadedAndUnloadedDoesNotReturn) {
  const auto& model = default_robot();
  const HoldRun run = hold_cycle(model, stick_all(model, uniform_directions(model, FrictionDirection::Pulling)));
  ASSERT_EQ(run.steps.size(), 6u);
  EXPECT_GE(run.residual, 1e-5) << "the tool came back: no hysteresis";
  EXPECT_LE(run.worst_excess, 1e-9) << "a hole holds more than μF_N";
  std::cout << fmt::format("[ hold ] C-c, +45.4 g and back in 3+3 increments: tool residual {:.4f} mm, "
                           "largest |f| − μF_N {:.3e} N\n",
                           1e3 * run.residual, run.worst_excess);
  // Loading deflects it: the tool sinks while the payload grows.
  EXPECT_LT(run.steps[2].X_WT.translation().z(), run.steps[0].X_WT.translation().z());
}

TEST(StickSlipHold, WithoutFrictionAHeldArmReturns) {
  const auto model = test::variant(test::no_friction);
  const HoldRun run = hold_cycle(model, stick_all(model, uniform_directions(model, FrictionDirection::Pulling)));
  ASSERT_EQ(run.steps.size(), 6u);
  EXPECT_LT(run.residual, 1e-9);
}

}  // namespace
}  // namespace slender::statics
