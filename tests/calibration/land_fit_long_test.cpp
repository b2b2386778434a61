// slender fit --params land (issue 16 item 5): the pivot land's width and the rods' modulus
// recovered from synthetic test-iv deflections of the straight arm made with both perturbed, and
// the C-c arm's deflections predicted from them (about a minute: a fit of the whole robot). On the
// horizontal rig, where the land's solves converge over the widths the fit tries (on the vertical
// rig several do not at 2 mm and more: docs/validation.md).
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "slender/calibration/parameter_fit.hpp"
#include "slender/model/mounting.hpp"
#include "fit_test_support.hpp"
#include "test_support.hpp"

namespace slender::calibration {
namespace {

using FP = FitParameter;

const model::RobotDescription& robot() { return test::default_robot().description(); }

StiffnessPrediction predict(const model::RobotDescription& robot, TestShape shape) {
  auto mounted = robot;
  mounted.base = model::horizontal_rig_base();
  StiffnessTestOptions o;
  o.shapes = {shape};
  o.holds = {statics::Hold::Displacement};
  return predict_stiffness_test(model::RobotModel::compile(mounted), o);
}

std::vector<double> deflections(const StiffnessPrediction& p) {
  std::vector<double> d;
  for (const auto& point : p.curves.front().points)
    if (point.payload_mass > 0) d.push_back(point.deflection);
  return d;
}

using test_fit::find;

TEST(PivotLandFit, RecoversTheLandAndTheRodsFromTheStraightArmAndPredictsTheCcArm) {
  constexpr double kModulusScale = 1.3, kLandMm = 0.7;  // the truth: E × 1.3, a 0.7 mm land
  const auto truth = scale_robot(robot(), {FP::BackboneModulus, FP::Land}, {kModulusScale, kLandMm});
  ASSERT_DOUBLE_EQ(truth.sections.front().joint_land, 0.7e-3);
  const auto straight = predict(truth, TestShape::Straight);
  ASSERT_TRUE(straight.is_predicted()) << straight.message;
  std::mt19937_64 rng(16);
  FitMeasurements data;
  data.base = model::horizontal_rig_base();
  data.stiffness.push_back(synthetic_stiffness_measurement(straight, 2e-5, rng));
  data.stiffness.front().source = "synthetic-iv-straight";
  ASSERT_EQ(data.stiffness.front().samples.size(), 3u);

  const auto fit = fit_parameters(robot(), {FP::BackboneModulus, FP::Land}, data);
  ASSERT_TRUE(fit.is_fitted()) << fit.message;
  const auto& modulus = find(fit, FP::BackboneModulus);
  const auto& land = find(fit, FP::Land);
  ASSERT_TRUE(land.identifiable);
  // Three deflections of one curve see the rods and the land nearly along one direction (their
  // correlation is about −0.99): each within four of its standard errors, and the land within 10 %.
  EXPECT_NEAR(land.scale, kLandMm, 0.1 * kLandMm) << land.scale << " ± " << land.standard_error;
  EXPECT_NEAR(land.scale, kLandMm, 4 * land.standard_error) << land.scale << " ± " << land.standard_error;
  ASSERT_TRUE(modulus.identifiable);
  EXPECT_NEAR(modulus.scale, kModulusScale, 4 * modulus.standard_error) << modulus.scale << " ± " << modulus.standard_error;
  EXPECT_LT(fit.rms_after, 1e-4);

  // The C-c arm's deflections from the fitted robot, against the truth's: within 10 %.
  const auto truth_cc = predict(truth, TestShape::Cc), fitted_cc = predict(fit.fitted, TestShape::Cc);
  ASSERT_TRUE(truth_cc.is_predicted()) << truth_cc.message;
  ASSERT_TRUE(fitted_cc.is_predicted()) << fitted_cc.message;
  const auto expected = deflections(truth_cc), got = deflections(fitted_cc);
  ASSERT_EQ(expected.size(), 3u);
  ASSERT_EQ(got.size(), 3u);
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(got[i], expected[i], 0.1 * expected[i]) << i;
}

}  // namespace
}  // namespace slender::calibration
