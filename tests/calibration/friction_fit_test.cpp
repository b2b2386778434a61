#include "slender/calibration/friction_fit.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "slender/core/error.hpp"
#include "slender/core/units.hpp"

namespace slender::calibration {
namespace {

using ::testing::HasSubstr;

const std::vector<double> kMassesKg = {0.8908, 1.0908, 2.0908, 3.0908, 4.0908};
const std::vector<double> kAnglesDeg = {1.25, 5.0, 10.25, 15.0, 20.0};

/// The stated true law of the synthetic data set, ψ in degrees.
double true_mu_deg(double psi_deg) { return 0.12 + 0.004 * psi_deg + 0.0002 * psi_deg * psi_deg; }

/// Load cell reading at slip for weight W and μ at angle θ (model-notes §5).
double load_cell(double weight, double mu, double theta) {
  const double s = std::sin(0.5 * theta);
  return weight * (1.0 + mu * s) / (1.0 - mu * s);
}

/// Samples at every angle and weight, `repeats` each, rows numbered from 2; noise σ [N] on F.
FrictionDataset synthetic(const std::vector<double>& angles_deg, double noise, int repeats, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, noise > 0.0 ? noise : 1.0);
  FrictionDataset d;
  int row = 2;
  for (double deg : angles_deg)
    for (double m : kMassesKg)
      for (int r = 0; r < repeats; ++r) {
        const double theta = units::deg_to_rad(deg), w = m * units::kStandardGravity;
        const double f = load_cell(w, true_mu_deg(deg), theta) + (noise > 0.0 ? gauss(rng) : 0.0);
        d.samples.push_back({theta, w, f, row++});
      }
  return d;
}

/// The true law with ψ in rad.
std::array<double, 3> true_coefficients_rad() {
  const double k = units::kDegPerRad;
  return {0.12, 0.004 * k, 0.0002 * k * k};
}

std::string error_of(const FrictionDataset& d, const FitOptions& options = {}) {
  try {
    (void)fit_friction(d, options);
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected InvalidArgument";
  return "";
}

TEST(FrictionFit, ForcesFollowTheRigReading) {
  const FrictionSample s{units::deg_to_rad(10.0), 10.0, 12.0, 1};
  EXPECT_DOUBLE_EQ(friction_force(s), 2.0);
  EXPECT_DOUBLE_EQ(normal_force(s), 22.0 * std::sin(units::deg_to_rad(5.0)));
}

TEST(FrictionFit, ExactDataRecoverMuPerAngleAndTheQuadratic) {
  const FrictionFit fit = fit_friction(synthetic(kAnglesDeg, 0.0, 1, 0));
  ASSERT_EQ(fit.angles.size(), 5u);
  EXPECT_EQ(fit.sample_count, 25);
  for (size_t i = 0; i < kAnglesDeg.size(); ++i) {
    const auto& a = fit.angles[i];
    EXPECT_NEAR(units::rad_to_deg(a.cable_angle), kAnglesDeg[i], 1e-12);
    EXPECT_EQ(a.sample_count, 5);
    EXPECT_NEAR(a.mu, true_mu_deg(kAnglesDeg[i]), 1e-12);
    EXPECT_NEAR(a.mu_standard_error, 0.0, 1e-12);
    EXPECT_NEAR(a.r_squared, 1.0, 1e-12);
    for (double r : a.residuals) EXPECT_NEAR(r, 0.0, 1e-12);
  }
  const auto c = fit.coefficients();
  const auto t = true_coefficients_rad();
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[i], t[i], 1e-12 * std::max(1.0, std::abs(t[i]))) << "c" << i;
  const auto cd = fit.coefficients_per_degree();
  EXPECT_NEAR(cd[0], 0.12, 1e-12);
  EXPECT_NEAR(cd[1], 0.004, 1e-12);
  EXPECT_NEAR(cd[2], 0.0002, 1e-12);
  EXPECT_FALSE(fit.is_exact_fit);
  EXPECT_EQ(fit.degrees_of_freedom, 2);
  for (double r : fit.quadratic_residuals) EXPECT_NEAR(r, 0.0, 1e-12);
  EXPECT_NEAR(fit.mu(units::deg_to_rad(7.0)), true_mu_deg(7.0), 1e-12);
}

TEST(FrictionFit, ExactLinesThroughTheOriginGiveTheirSlopes) {
  // Known μ per angle, not on any law: each line's slope comes back exactly.
  const std::vector<double> mus = {0.3, 0.1, 0.25, 0.2};
  FrictionDataset d;
  int row = 1;
  for (size_t i = 0; i < mus.size(); ++i)
    for (double w : {5.0, 10.0, 40.0}) {
      const double theta = units::deg_to_rad(4.0 + 6.0 * static_cast<double>(i));
      d.samples.push_back({theta, w, load_cell(w, mus[i], theta), row++});
    }
  const FrictionFit fit = fit_friction(d);
  ASSERT_EQ(fit.angles.size(), 4u);
  for (size_t i = 0; i < mus.size(); ++i) EXPECT_NEAR(fit.angles[i].mu, mus[i], 1e-12);
  EXPECT_EQ(fit.degrees_of_freedom, 1);
  EXPECT_TRUE(fit.has_uncertainty());
}

TEST(FrictionFit, NoisyDataRecoverTheTrueCoefficientsWithinThreeSigma) {
  const FrictionFit fit = fit_friction(synthetic(kAnglesDeg, 0.02, 3, 12345));
  ASSERT_TRUE(fit.has_uncertainty());
  const auto c = fit.coefficients();
  const auto se = fit.standard_errors();
  const auto t = true_coefficients_rad();
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(se[i], 0.0);
    EXPECT_LT(std::abs(c[i] - t[i]), 3.0 * se[i]) << "c" << i << " = " << c[i] << " ± " << se[i] << ", true " << t[i];
  }
  for (size_t i = 0; i < fit.angles.size(); ++i) {
    const auto& a = fit.angles[i];
    EXPECT_LT(std::abs(a.mu - true_mu_deg(kAnglesDeg[i])), 3.0 * a.mu_standard_error) << kAnglesDeg[i] << "°";
    EXPECT_EQ(a.residuals.size(), 15u);
  }
  // The per-degree form is the same law.
  const auto cd = fit.coefficients_per_degree();
  const double psi_deg = 12.0;
  EXPECT_NEAR(cd[0] + cd[1] * psi_deg + cd[2] * psi_deg * psi_deg, fit.mu(units::deg_to_rad(psi_deg)), 1e-14);
  const auto sd = fit.standard_errors_per_degree();
  EXPECT_NEAR(sd[1], se[1] / units::kDegPerRad, 1e-15);
}

TEST(FrictionFit, StandardErrorsCoverTheTruthAcrossSeeds) {
  // Coverage over many noisy data sets: the per-angle errors propagated (and inflated by a
  // reduced χ² above 1) should hold the truth within ±3σ nearly always, within ±1σ about 68 %.
  int inside = 0, inside_1 = 0, total = 0;
  for (unsigned seed = 1; seed <= 200; ++seed) {
    const FrictionFit fit = fit_friction(synthetic(kAnglesDeg, 0.02, 3, seed));
    const auto c = fit.coefficients();
    const auto se = fit.standard_errors();
    const auto t = true_coefficients_rad();
    for (int i = 0; i < 3; ++i, ++total) {
      inside += std::abs(c[i] - t[i]) < 3.0 * se[i] ? 1 : 0;
      inside_1 += std::abs(c[i] - t[i]) < se[i] ? 1 : 0;
    }
  }
  EXPECT_GT(static_cast<double>(inside) / total, 0.97);
  EXPECT_GT(static_cast<double>(inside_1) / total, 0.6);
  EXPECT_LT(static_cast<double>(inside_1) / total, 0.9);
}

TEST(FrictionFit, ThreeAnglesGiveAnExactFitWithoutUncertainty) {
  const FrictionFit fit = fit_friction(synthetic({1.25, 10.25, 20.0}, 0.02, 3, 7));
  EXPECT_TRUE(fit.is_exact_fit);
  EXPECT_FALSE(fit.has_uncertainty());
  EXPECT_EQ(fit.degrees_of_freedom, 0);
  for (double r : fit.quadratic_residuals) EXPECT_NEAR(r, 0.0, 1e-12);
  for (double s : fit.standard_errors()) EXPECT_EQ(s, 0.0);
  EXPECT_EQ(fit.mu_standard_error(0.1), 0.0);
  for (const auto& a : fit.angles) EXPECT_NEAR(fit.mu(a.cable_angle), a.mu, 1e-12);
}

TEST(FrictionFit, SamplesGroupByAngleInAnyOrder) {
  FrictionDataset d = synthetic(kAnglesDeg, 0.0, 1, 0);
  std::reverse(d.samples.begin(), d.samples.end());
  const FrictionFit fit = fit_friction(d);
  ASSERT_EQ(fit.angles.size(), 5u);
  EXPECT_NEAR(units::rad_to_deg(fit.angles.front().cable_angle), 1.25, 1e-12);
  EXPECT_THAT(fit.angles.front().rows, ::testing::ElementsAre(6, 5, 4, 3, 2));
}

TEST(FrictionFit, FewerThanThreeAnglesIsAnError) {
  const std::string e = error_of(synthetic({5.0, 10.0}, 0.0, 1, 0));
  EXPECT_THAT(e, HasSubstr("2 distinct cable angles"));
  EXPECT_THAT(e, HasSubstr("5° (rows 2–6)"));
  EXPECT_THAT(e, HasSubstr("10° (rows 7–11)"));
  EXPECT_THAT(e, HasSubstr("at least three"));
  EXPECT_THAT(error_of(FrictionDataset{}), HasSubstr("0 distinct cable angles"));
}

TEST(FrictionFit, ASingleSampleAtAnAngleIsAnErrorNamingItsRow) {
  FrictionDataset d = synthetic({5.0, 10.0, 15.0}, 0.0, 1, 0);
  d.samples.push_back({units::deg_to_rad(20.0), 10.0, 11.0, 42});
  d.source = "bad.csv";
  const std::string e = error_of(d);
  EXPECT_THAT(e, HasSubstr("bad.csv: cable angle 20° (row 42): a single sample"));
}

TEST(FrictionFit, ASingleWeightAtAnAngleIsAnErrorNamingItsRows) {
  FrictionDataset d = synthetic({5.0, 10.0, 15.0}, 0.0, 1, 0);
  for (int row : {30, 31, 33}) d.samples.push_back({units::deg_to_rad(20.0), 10.0, 11.0, row});
  const std::string e = error_of(d);
  EXPECT_THAT(e, HasSubstr("cable angle 20° (rows 30, 31, 33): a single weight (10 N)"));
}

TEST(FrictionFit, BadValuesAreErrorsNamingTheRow) {
  struct Case {
    double angle, weight, load;
    std::string expected;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const double a = units::deg_to_rad(5.0);
  const std::vector<Case> cases = {
      {a, 10.0, -1.0, "row 99: load-cell force must be positive, got -1 N"},
      {a, 10.0, 0.0, "row 99: load-cell force must be positive, got 0 N"},
      {a, -2.0, 10.0, "row 99: weight force must be positive, got -2 N"},
      {a, 0.0, 10.0, "row 99: weight force must be positive, got 0 N"},
      {0.0, 10.0, 11.0, "row 99: cable angle must be in (0°, 180°), got 0°"},
      {-a, 10.0, 11.0, "row 99: cable angle must be in (0°, 180°), got -5°"},
      {units::kPi, 10.0, 11.0, "row 99: cable angle must be in (0°, 180°), got 180°"},
      {nan, 10.0, 11.0, "row 99: cable angle is not a finite number"},
      {a, inf, 11.0, "row 99: weight force is not a finite number"},
      {a, 10.0, nan, "row 99: load-cell force is not a finite number"},
  };
  for (const auto& c : cases) {
    FrictionDataset d = synthetic(kAnglesDeg, 0.0, 1, 0);
    d.samples.insert(d.samples.begin() + 3, {c.angle, c.weight, c.load, 99});
    d.source = "bad.csv";
    EXPECT_THAT(error_of(d), HasSubstr("bad.csv: " + c.expected)) << c.expected;
  }
}

TEST(FrictionFit, NegativeFrictionFromNoiseIsData) {
  // At a small angle noise can make F < W: that is a reading, not an error.
  FrictionDataset d = synthetic(kAnglesDeg, 0.0, 1, 0);
  d.samples[0].load_cell_force = d.samples[0].weight_force - 0.01;
  EXPECT_NO_THROW((void)fit_friction(d));
}

TEST(FrictionFit, OptionsAreValidated) {
  const FrictionDataset d = synthetic(kAnglesDeg, 0.0, 1, 0);
  FitOptions o;
  o.angle_tolerance = -1.0;
  EXPECT_THAT(error_of(d, o), HasSubstr("angle_tolerance"));
  o = {};
  o.standard_error_floor = 0.0;
  EXPECT_THAT(error_of(d, o), HasSubstr("standard_error_floor"));
}

}  // namespace
}  // namespace slender::calibration
