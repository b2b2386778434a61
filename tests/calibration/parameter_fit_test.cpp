// slender fit: recovering known parameters from data the model made with noise, telling what the
// data cannot identify, and refusing bad requests.
#include "slender/calibration/parameter_fit.hpp"

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "slender/core/error.hpp"
#include "slender/model/mounting.hpp"
#include "fit_test_support.hpp"
#include "test_support.hpp"

namespace slender::calibration {
namespace {

using ::testing::HasSubstr;
using FP = FitParameter;

template <typename F>
void expect_invalid(F&& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const InvalidArgument& e) {
    for (const auto& p : parts) EXPECT_THAT(e.what(), HasSubstr(p));
  }
}

const model::RobotDescription& robot() { return test::default_robot().description(); }

/// Test-ii data made by `truth` with noise σ [m].
SectionMeasurement section_data(const model::RobotDescription& truth, double noise, unsigned seed,
                                const SectionTestOptions& o = {}) {
  const auto model = model::RobotModel::compile(section_test_robot(truth, o, model::test_rig_base()));
  const auto p = predict_section_test(model, o);
  EXPECT_TRUE(p.is_predicted()) << p.message;
  std::mt19937_64 rng(seed);
  auto m = synthetic_section_measurement(p, noise, rng);
  m.source = "synthetic-ii";
  return m;
}

/// Test-iv data (straight, displacement hold) made by `truth` with noise σ [m].
StiffnessMeasurement stiffness_data(const model::RobotDescription& truth, double noise, unsigned seed) {
  auto mounted = truth;
  mounted.base = model::test_rig_base();
  StiffnessTestOptions o;
  o.shapes = {TestShape::Straight};
  o.holds = {statics::Hold::Displacement};
  const auto p = predict_stiffness_test(model::RobotModel::compile(mounted), o);
  EXPECT_TRUE(p.is_predicted()) << p.message;
  std::mt19937_64 rng(seed);
  auto m = synthetic_stiffness_measurement(p, noise, rng);
  m.source = "synthetic-iv";
  return m;
}

using test_fit::find;

TEST(FitParameters, NamesParseAndScaleTheRightQuantities) {
  const auto p = parse_fit_parameters("cable_EA, mu,E_backbone,disk_mass");
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0], FP::CableStiffness);
  EXPECT_STREQ(parameter_name(p[3]), "disk_mass");
  expect_invalid([] { parse_fit_parameters("mu,friction"); },
                 {"unknown parameter 'friction'", "known: cable_EA, mu, E_backbone, disk_mass"});
  expect_invalid([] { parse_fit_parameters("mu,mu"); }, {"'mu' is given twice"});
  expect_invalid([] { parse_fit_parameters("mu,,E_backbone"); }, {"empty name"});

  const auto s = scale_robot(robot(), p, {0.5, 2.0, 3.0, 4.0});
  for (size_t k = 0; k < s.cables.size(); ++k)
    EXPECT_DOUBLE_EQ(s.cables[k].axial_stiffness, 0.5 * robot().cables[k].axial_stiffness);
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(s.friction.coefficients[i], 2.0 * robot().friction.coefficients[i]);
  for (size_t k = 0; k < s.sections.size(); ++k) {
    EXPECT_DOUBLE_EQ(s.sections[k].backbone.youngs_modulus, 3.0 * robot().sections[k].backbone.youngs_modulus);
    EXPECT_DOUBLE_EQ(s.sections[k].disk.mass, 4.0 * robot().sections[k].disk.mass);
  }
  expect_invalid([&] { scale_robot(robot(), p, {1, 1, 0, 1}); }, {"scale of E_backbone must be positive"});
  expect_invalid([&] { scale_robot(robot(), p, {1, 1}); }, {"4 parameters but 2 scales"});
}

TEST(FitParameters, TheLandScalesTheFilesLandOrOneMillimetreWhereThereIsNone) {
  const auto p = parse_fit_parameters("land");
  ASSERT_EQ(p, std::vector<FP>{FP::Land});
  const auto first = scale_robot(robot(), p, {0.7});  // the default robot has no land: 0.7 × 1 mm
  for (const auto& s : first.sections) EXPECT_DOUBLE_EQ(s.joint_land, 0.7 * kLandReference);
  const auto again = scale_robot(first, p, {2.0});  // a robot with a land: its own value scaled
  for (const auto& s : again.sections) EXPECT_DOUBLE_EQ(s.joint_land, 1.4e-3);
  EXPECT_EQ(land_reference(test::tdcr_robot().description().sections.front()), 0.0);  // no land on a continuous backbone
}

TEST(FitParameters, ResidualsVanishForDataMadeByTheSameRobot) {
  FitMeasurements data;
  data.section.push_back(section_data(robot(), 0.0, 1));
  const auto r = measurement_residuals(robot(), data);
  ASSERT_TRUE(r.is_predicted()) << r.message;
  EXPECT_EQ(r.values.size(), data.residual_count());
  EXPECT_EQ(r.values.size(), 320);
  EXPECT_LT(r.values.cwiseAbs().maxCoeff(), 1e-12);
}

TEST(FitParameters, RecoversExactParametersFromNoiseFreeData) {
  const auto truth = scale_robot(robot(), {FP::Friction, FP::BackboneModulus}, {1.25, 0.8});
  FitMeasurements data;
  data.section.push_back(section_data(truth, 0.0, 1));
  const auto fit = fit_parameters(robot(), {FP::Friction, FP::BackboneModulus}, data);
  ASSERT_TRUE(fit.is_fitted()) << fit.message;
  EXPECT_NEAR(find(fit, FP::Friction).scale, 1.25, 1e-4);
  EXPECT_NEAR(find(fit, FP::BackboneModulus).scale, 0.8, 1e-4);
  EXPECT_GT(fit.rms_before, 1e-5);
  EXPECT_LT(fit.rms_after, 1e-7);
}

TEST(FitParameters, RecoversKnownParametersFromNoisyDataWithinTheirErrors) {
  const auto truth = scale_robot(robot(), {FP::Friction, FP::BackboneModulus}, {1.3, 0.85});
  const double noise = 2e-5;  // 0.02 mm
  FitMeasurements data;
  data.section.push_back(section_data(truth, noise, 11));
  const auto fit = fit_parameters(robot(), {FP::Friction, FP::BackboneModulus}, data);
  ASSERT_TRUE(fit.is_fitted()) << fit.message;
  for (const auto& [p, value] : std::vector<std::pair<FP, double>>{{FP::Friction, 1.3}, {FP::BackboneModulus, 0.85}}) {
    const auto& f = find(fit, p);
    EXPECT_TRUE(f.identifiable) << f.name;
    EXPECT_LT(std::abs(f.scale - value), 4.0 * f.standard_error) << f.name << " = " << f.scale << " ± " << f.standard_error;
    EXPECT_LT(f.standard_error, 0.05) << f.name;
  }
  // The residual after the fit is the noise.
  EXPECT_NEAR(fit.sigma, noise, 0.2 * noise);
  EXPECT_GT(fit.rms_before, 3.0 * noise);
  ASSERT_EQ(fit.covariance.rows(), 2);
  EXPECT_NEAR(std::sqrt(fit.covariance(0, 0)), find(fit, FP::Friction).standard_error, 1e-12);
  // The fitted robot carries the fitted values.
  EXPECT_NEAR(fit.fitted.friction.coefficients[0], robot().friction.coefficients[0] * find(fit, FP::Friction).scale, 1e-15);
}

TEST(FitParameters, AParameterTheDataDoNotSeeIsNotIdentifiableAndNotApplied) {
  // Test ii is set by the inverse statics: its shape does not depend on the cables' EA at all.
  const auto truth = scale_robot(robot(), {FP::Friction}, {1.2});
  FitMeasurements data;
  data.section.push_back(section_data(truth, 1e-5, 4));
  const auto fit = fit_parameters(robot(), {FP::CableStiffness, FP::Friction}, data);
  ASSERT_TRUE(fit.is_fitted()) << fit.message;
  const auto& ea = find(fit, FP::CableStiffness);
  EXPECT_FALSE(ea.identifiable);
  EXPECT_DOUBLE_EQ(ea.scale, 1.0);
  EXPECT_DOUBLE_EQ(fit.fitted.cables.front().axial_stiffness, robot().cables.front().axial_stiffness);
  const auto& mu = find(fit, FP::Friction);
  EXPECT_TRUE(mu.identifiable);
  EXPECT_LT(std::abs(mu.scale - 1.2), 4.0 * mu.standard_error);
  EXPECT_EQ(fit.covariance.rows(), 1);
}

TEST(FitParameters, RecoversTheCablesStiffnessFromDeflections) {
  const auto truth = scale_robot(robot(), {FP::CableStiffness}, {0.7});
  FitMeasurements data;
  data.stiffness.push_back(stiffness_data(truth, 1e-4, 9));
  ASSERT_EQ(data.stiffness.front().samples.size(), 3u);
  const auto fit = fit_parameters(robot(), {FP::CableStiffness}, data);
  ASSERT_TRUE(fit.is_fitted()) << fit.message;
  const auto& ea = find(fit, FP::CableStiffness);
  EXPECT_TRUE(ea.identifiable);
  EXPECT_LT(std::abs(ea.scale - 0.7), std::max(4.0 * ea.standard_error, 0.01)) << ea.scale << " ± " << ea.standard_error;
}

TEST(FitParameters, RefusesBadRequests) {
  FitMeasurements none;
  expect_invalid([&] { fit_parameters(robot(), {FP::Friction}, none); }, {"no measurements"});
  FitMeasurements one;
  one.stiffness.push_back(StiffnessMeasurement{"one.csv", {}, {StiffnessSample{2, TestShape::Straight, 0.0454, 0.02}}});
  expect_invalid([&] { fit_parameters(robot(), {FP::Friction}, one); }, {"1 residuals cannot determine 1 parameters"});
  expect_invalid([&] { fit_parameters(robot(), {}, one); }, {"no parameter to fit"});
  expect_invalid([&] { fit_parameters(robot(), {FP::Friction, FP::Friction}, one); }, {"mu is given twice"});
  ParameterFitOptions o;
  o.difference_step = 0;
  expect_invalid([&] { o.validate(); }, {"difference step must be in (0, 0.1]"});
  // A measurement that does not fit its experiment is named with its row.
  FitMeasurements bad;
  auto m = section_data(robot(), 0.0, 1);
  m.samples[3].disk = 12;
  bad.section.push_back(m);
  expect_invalid([&] { fit_parameters(robot(), {FP::Friction}, bad); }, {"synthetic-ii: row 5: disk 12 is outside 0–8"});
}

}  // namespace
}  // namespace slender::calibration
