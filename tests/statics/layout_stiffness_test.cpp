#include "slender/statics/layout_stiffness.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "slender/core/units.hpp"
#include "statics_test_support.hpp"

namespace slender::statics {
namespace {

using units::deg_to_rad;

const AxisHold& hold_of(const LayoutStiffness& layout, int section, BendingAxis axis) {
  for (const AxisHold& h : layout.axes)
    if (h.section == section && h.axis == axis) return h;
  throw std::runtime_error("no such axis");
}

// One body section held by two cables at levers +r and −r/2 (phases 90° and −30°): each side's K is
// its one cable's EA/ℓ·d², ℓ the section's length plus the outside length.
TEST(LayoutStiffness, TwoCablesAtKnownLeversGiveTheClosedForm) {
  const double r = 5e-3, outside = 0.2;
  const model::RobotModel m = test::variant([&](model::RobotDescription& d) {
    d.sections.resize(1);
    d.cables.resize(2);
    d.cables[0].hole = {r, deg_to_rad(90), 1e-3};
    d.cables[1].hole = {r, deg_to_rad(-30), 1e-3};
    for (auto& c : d.cables) c.outside_length = outside;
  });
  const LayoutStiffness layout = layout_stiffness(m);
  ASSERT_EQ(layout.axes.size(), 1u);
  const AxisHold& h = layout.axes[0];
  EXPECT_EQ(h.axis, BendingAxis::X);
  EXPECT_EQ(h.joint_count, 8);
  const double EA = m.cables()[0].axial_stiffness, ell = outside + m.sections()[0].length;
  ASSERT_EQ(h.levers.size(), 2u);
  EXPECT_NEAR(h.levers[0].lever, r, 1e-12);
  EXPECT_NEAR(h.levers[1].lever, -r / 2, 1e-12);
  EXPECT_NEAR(h.levers[0].axial_stiffness, EA / ell, 1e-9 * EA / ell);
  // A bend towards +y lengthens the −y cable (lever −r/2); one towards −y the +y cable.
  EXPECT_NEAR(h.own_positive, EA / ell * r * r / 4, 1e-9 * EA / ell * r * r);
  EXPECT_NEAR(h.own_negative, EA / ell * r * r, 1e-9 * EA / ell * r * r);
  EXPECT_DOUBLE_EQ(h.crossing_positive, h.own_positive);
  EXPECT_NEAR(h.min_own_lever, r / 2, 1e-12);
  EXPECT_EQ(layout.weakest, 0);
  EXPECT_TRUE(layout.weakest_positive);
}

// Model-notes §7: the default layout's sections 8 and 9 hang on levers of 5.7·sin 18° = 1.76 mm, and
// section 9 (the longer cables) is the weakest of the arm.
TEST(LayoutStiffness, DefaultRobotsSections8And9HaveTheShortLevers) {
  const model::RobotModel& m = test::default_robot();
  const LayoutStiffness layout = layout_stiffness(m);
  const double lever = 5.7e-3 * std::sin(deg_to_rad(18));
  EXPECT_NEAR(lever, 1.7614e-3, 1e-7);
  for (const int s : {7, 8}) {
    const AxisHold& h = hold_of(layout, s, BendingAxis::X);
    EXPECT_NEAR(h.min_own_lever, lever, 1e-9) << "section " << s + 1;
    // Symmetric pair: both directions alike, each one cable's EA/ℓ·d².
    EXPECT_NEAR(h.own_positive, h.own_negative, 1e-9 * h.own_positive);
    const model::Cable& c = m.cables()[2 * s];
    const double ell = c.outside_length + m.sections()[s].length * (s + 1);
    EXPECT_NEAR(h.own_positive, c.axial_stiffness / ell * lever * lever, 1e-6 * h.own_positive);
  }
  ASSERT_GE(layout.weakest, 0);
  EXPECT_EQ(layout.axes[layout.weakest].section, 8);
  // The body sections have one axis, the twin-pivot tip sections two of 5 joints each.
  EXPECT_EQ(layout.axes.size(), 10u + 2u * 3u);
  EXPECT_EQ(hold_of(layout, 10, BendingAxis::Y).joint_count, 5);
  // Every cable crossing a section holds it too: section 1 is crossed by all 29, but s12c1, at 180°, is
  // on the pivot line (no lever about x).
  const AxisHold& first = hold_of(layout, 0, BendingAxis::X);
  EXPECT_EQ(first.levers.size(), 28u);
  for (const CableLever& c : first.levers) EXPECT_NE(m.cables()[c.cable].name, "s12c1");
}

// The compact layout (phases 90° ± 15°·n) puts sections 8 and 9 at 30° from the pivot line:
// levers 2.85 mm, (sin 30°/sin 18°)² = 2.62 times the stiffness.
TEST(LayoutStiffness, CompactLayoutIsStifferWhereTheDefaultIsWeak) {
  const model::RobotModel compact = io::load_robot(test::source_path("robots/aeroengine-16dof-compact.yaml"));
  const LayoutStiffness a = layout_stiffness(test::default_robot()), b = layout_stiffness(compact);
  const double ratio = std::pow(std::sin(deg_to_rad(30)) / std::sin(deg_to_rad(18)), 2);
  for (const int s : {7, 8})
    EXPECT_NEAR(hold_of(b, s, BendingAxis::X).own_positive / hold_of(a, s, BendingAxis::X).own_positive, ratio, 1e-6);
  EXPECT_NEAR(hold_of(b, 8, BendingAxis::X).min_own_lever, 2.85e-3, 1e-9);
  EXPECT_GT(b.axes[b.weakest].own_weakest(), 2.0 * a.axes[a.weakest].own_weakest());
}

// A continuous backbone (the TDCR): three cables at 120°, its β_y counted as axis x and β_x as y; the
// chords' length change at the straight arm gives the holes' coordinates as levers.
TEST(LayoutStiffness, ContinuousSectionsUseTheHolesCoordinates) {
  const model::RobotModel& m = test::tdcr_robot();
  const LayoutStiffness layout = layout_stiffness(m);
  ASSERT_EQ(layout.axes.size(), 4u);
  const AxisHold& x = hold_of(layout, 1, BendingAxis::X);
  const AxisHold& y = hold_of(layout, 1, BendingAxis::Y);
  const double r = 10e-3, EA_l = m.cables()[3].axial_stiffness / (m.cables()[3].outside_length + 0.4);
  // Bend towards +y: the cables at −30° and 210° (y = −r/2) lengthen; towards −y the one at 90°.
  EXPECT_NEAR(x.own_positive, EA_l * 2 * r * r / 4, 1e-6 * x.own_positive);
  EXPECT_NEAR(x.own_negative, EA_l * r * r, 1e-6 * x.own_negative);
  // Bend towards +x: the cable at 210° (x = −r·cos 30°); towards −x the one at −30°.
  EXPECT_NEAR(y.own_positive, EA_l * 0.75 * r * r, 1e-6 * y.own_positive);
  EXPECT_NEAR(y.own_negative, EA_l * 0.75 * r * r, 1e-6 * y.own_negative);
}

}  // namespace
}  // namespace slender::statics
