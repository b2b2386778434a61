// The backbone rods' peak bending strain (issue 16, model-notes §7): ε = d·|θ|/(2·ℓ_f), its joint,
// and the flag above backbone.strain_limit_pct.
#include <cmath>

#include <gtest/gtest.h>

#include "slender/core/error.hpp"
#include "slender/io/robot_file.hpp"
#include "slender/statics/rod_strain.hpp"
#include "test_support.hpp"

namespace slender::statics {
namespace {

TEST(RodStrain, ATipJointOnItsInterlockStrainsItsRodsByDThetaOverTwiceTheFreeLength) {
  const auto& model = test::default_robot();
  VectorX q = VectorX::Zero(model.coordinate_count());
  const int last = static_cast<int>(model.joints().size()) - 1;
  const double interlock = model.joints()[last].upper;  // 18°
  q[model.joints()[last].coordinate] = interlock;
  q[model.joints()[0].coordinate] = -0.01;  // a body joint bent a little the other way
  const RodStrain s = peak_rod_strain(model, q);
  EXPECT_EQ(s.joint, last);
  EXPECT_NEAR(s.strain, 0.6e-3 * interlock / (2 * 2.5e-3), 1e-15);  // 3.77 %: notes §7's tip figure
  EXPECT_NEAR(s.strain, 0.0377, 1e-4);
  EXPECT_EQ(s.limit, 0.06);
  EXPECT_FALSE(s.over_limit());
  EXPECT_EQ(s.over_limit_joint, -1);
}

TEST(RodStrain, AboveTheFilesStrainLimitItIsFlaggedAtTheFirstJointOverIt) {
  std::string text = test::read_file(test::source_path("robots/aeroengine-16dof.yaml"));
  // The tip stage's rods recover from 2 % only.
  const auto tip = text.find("  tip:");
  const auto at = text.find("material: NiTi}", tip);
  ASSERT_NE(at, std::string::npos);
  text.insert(at + std::string("material: NiTi").size(), ", strain_limit_pct: 2");
  const auto model = io::parse_robot(text, "low-limit.yaml");
  VectorX q = VectorX::Zero(model.coordinate_count());
  const int first_tip = model.sections()[10].first_joint;
  q[model.joints()[first_tip + 1].coordinate] = 0.10;  // 1.2 %: within
  EXPECT_FALSE(peak_rod_strain(model, q).over_limit());
  q[model.joints()[first_tip + 3].coordinate] = -0.20;  // 2.4 %: over
  const RodStrain s = peak_rod_strain(model, q);
  EXPECT_TRUE(s.over_limit());
  EXPECT_EQ(s.over_limit_joint, first_tip + 3);
  EXPECT_EQ(s.joint, first_tip + 3);
  EXPECT_EQ(s.limit, 0.02);
}

TEST(RodStrain, AContinuousBackboneStrainsByItsBendsMagnitudeOverTheSegment) {
  const auto& model = test::tdcr_robot();
  VectorX q = VectorX::Zero(model.coordinate_count());
  const auto& j = model.joints()[3];
  q[j.coordinate] = 0.03;
  q[j.coordinate + 1] = -0.04;
  if (j.twists) q[j.coordinate + 2] = 0.5;  // the twist strains in shear, not in bending
  const RodStrain s = peak_rod_strain(model, q);
  EXPECT_EQ(s.joint, 3);
  EXPECT_NEAR(s.strain, model.description().sections[0].backbone.rod_diameter * 0.05 / (2 * j.segment_length), 1e-15);
}

TEST(RodStrain, JointAnglesOfTheWrongSizeAreRefused) {
  EXPECT_THROW((void)peak_rod_strain(test::default_robot(), VectorX::Zero(3)), InvalidArgument);
}

}  // namespace
}  // namespace slender::statics
