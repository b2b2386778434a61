#include "slender/kinematics/cable_kinematics.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/kinematics/configuration.hpp"
#include "test_support.hpp"

namespace slender::kinematics {
namespace {

using test::default_robot;
using test::tdcr_robot;
using units::deg_to_rad;

TEST(CableKinematics, GapClosesExactlyAtTheInterlock) {
  const auto& model = default_robot();
  int checked = 0;
  for (const auto& cable : model.cables()) {
    for (const auto& piece : cable.pieces) {
      const auto& j = model.joints()[piece.joint];
      if (piece.lever == 0) continue;
      // The hole's own side closes when the joint bends towards it, up to that side's interlock.
      const double interlock = piece.lever > 0 ? j.upper : j.lower;
      EXPECT_NEAR(piece.rest_gap + bevel_gap_change(piece.lever, piece.face_slope, interlock), 0.0, 1e-15);
      // Bending away opens it.
      EXPECT_GT(bevel_gap_change(piece.lever, piece.face_slope, -interlock), 0.0);
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(CableKinematics, StraightRobotHasNoLengthChange) {
  for (const auto* model : {&default_robot(), &tdcr_robot()}) {
    const VectorX dL = cable_length_changes(*model, VectorX::Zero(model->coordinate_count()));
    EXPECT_LT(dL.cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(CableKinematics, AntagonisticPairMovesOppositeWays) {
  const auto& model = default_robot();
  for (int s = 0; s < 10; ++s) {
    const int plus = model.find_cable("s" + std::to_string(s + 1) + "+");
    const int minus = model.find_cable("s" + std::to_string(s + 1) + "-");
    ASSERT_GE(plus, 0);
    ASSERT_GE(minus, 0);
    for (double theta_deg : {-10.0, 45.0, 90.0}) {
      SectionConfiguration c = straight_configuration(model);
      c[s].theta = deg_to_rad(theta_deg);
      const VectorX dL = cable_length_changes(model, joints_from_sections(model, c));
      // Bending towards +y shortens the +y cable and lengthens the −y one.
      EXPECT_EQ(dL[plus] < 0, theta_deg > 0) << "section " << s + 1;
      EXPECT_EQ(dL[minus] > 0, theta_deg > 0) << "section " << s + 1;
      // Cables of the sections before it do not cross its gaps.
      for (int k = 0; k < model.cable_count(); ++k)
        if (model.cables()[k].section < s) EXPECT_EQ(dL[k], 0.0);
    }
  }
}

TEST(CableKinematics, SmallBendMatchesLeverTimesAngle) {
  // To first order each gap shortens by d·θ: a cable of section 1 at lever d over 8 joints.
  const auto& model = default_robot();
  SectionConfiguration c = straight_configuration(model);
  c[0].theta = 1e-6;
  const VectorX dL = cable_length_changes(model, joints_from_sections(model, c));
  const int k = model.find_cable("s1+");
  EXPECT_NEAR(dL[k], -0.0057 * 1e-6, 1e-15);
}

MatrixX numeric_cable_jacobian(const model::RobotModel& model, const VectorX& q, double h) {
  MatrixX J(model.cable_count(), q.size());
  for (int i = 0; i < q.size(); ++i) {
    VectorX qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    J.col(i) = (cable_length_changes(model, qp) - cable_length_changes(model, qm)) / (2 * h);
  }
  return J;
}

TEST(CableKinematics, JacobianMatchesFiniteDifferences) {
  std::mt19937 rng(3);
  for (const auto* model : {&default_robot(), &tdcr_robot()}) {
    for (int trial = 0; trial < 3; ++trial) {
      VectorX q(model->coordinate_count());
      for (const auto& j : model->joints()) {
        const double lo = std::isfinite(j.lower) ? j.lower : -0.2, hi = std::isfinite(j.upper) ? j.upper : 0.2;
        std::uniform_real_distribution<double> u(0.95 * lo, 0.95 * hi);
        for (int k = 0; k < j.dof; ++k) q[j.coordinate + k] = u(rng);
      }
      const MatrixX J = cable_jacobian(*model, q);
      EXPECT_LT((J - numeric_cable_jacobian(*model, q, 1e-6)).cwiseAbs().maxCoeff(), 1e-9) << model->description().name;
    }
  }
}

TEST(CableKinematics, ContinuousChordMatchesConstantCurvatureClosedForm) {
  // A tendon at radius r, phase φ on a segment bent by θ towards δ: ΔL = −2n·(L/nθ)... per joint
  // the chord of a constant-curvature piece is 2·(ρ − r·cos(φ − δ))·sin(θ_j/2), ρ = Δℓ/θ_j.
  const auto& model = tdcr_robot();
  SectionConfiguration c = straight_configuration(model);
  c[0] = {deg_to_rad(40), deg_to_rad(90)};
  const VectorX dL = cable_length_changes(model, joints_from_sections(model, c));
  const double theta_j = deg_to_rad(40) / 10, dl = 0.02, r = 0.01;
  for (int t = 0; t < 3; ++t) {
    const double phase = deg_to_rad(std::array<double, 3>{90, -30, 210}[t]);
    const double chord = 2 * (dl / theta_j - r * std::cos(phase - deg_to_rad(90))) * std::sin(theta_j / 2);
    EXPECT_NEAR(dL[t], 10 * (chord - dl), 1e-14) << "tendon " << t;
  }
}

// The kinematic shape of a set of cable length changes: made by an even split inside the box, the
// length changes lead back to that split (29 cables hold the 16 numbers, 3 tendons the TDCR's 2 each).
TEST(CableKinematics, TheNearestEvenSplitOfAnEvenSplitsLengthChangesIsThatSplit) {
  std::mt19937 rng(17);
  for (const auto* model : {&default_robot(), &tdcr_robot()}) {
    const EvenSplitMap split = even_split_map(*model);
    for (int trial = 0; trial < 5; ++trial) {
      VectorX x(split.lower.size());
      for (int i = 0; i < x.size(); ++i) {
        const double lo = std::max(split.lower[i], -0.6), hi = std::min(split.upper[i], 0.6);
        x[i] = std::uniform_real_distribution<double>(0.9 * lo, 0.9 * hi)(rng);
      }
      const VectorX q = split.joints(x);
      const VectorX found = even_split_nearest_length_changes(*model, cable_length_changes(*model, q));
      EXPECT_LT((found - q).cwiseAbs().maxCoeff(), 1e-9) << model->description().name << " trial " << trial;
    }
  }
}

TEST(CableKinematics, ACableOfWeightZeroDoesNotPullTheNearestEvenSplit) {
  const auto& model = default_robot();
  SectionConfiguration c = straight_configuration(model);
  c[3].theta = deg_to_rad(8);
  c[11] = {deg_to_rad(30), deg_to_rad(120)};
  const VectorX q = joints_from_sections(model, c);
  VectorX dL = cable_length_changes(model, q);
  VectorX weights = VectorX::Ones(model.cable_count());
  dL[0] += 0.05;  // 50 mm off: a cable whose length the hold leaves free (held on tension)
  weights[0] = 0.0;
  EXPECT_LT((even_split_nearest_length_changes(model, dL, weights) - q).cwiseAbs().maxCoeff(), 1e-9);
  // Counted, it pulls the shape away.
  EXPECT_GT((even_split_nearest_length_changes(model, dL) - q).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(CableKinematics, TheNearestEvenSplitStaysWithinTheInterlocks) {
  // Length changes no shape within the interlocks makes (every cable 30 mm shorter): the answer is
  // on the box, every joint within its limits.
  const auto& model = default_robot();
  const VectorX q = even_split_nearest_length_changes(model, VectorX::Constant(model.cable_count(), -0.03));
  for (const auto& j : model.joints())
    for (int k = 0; k < j.dof; ++k) {
      EXPECT_GE(q[j.coordinate + k], j.lower - 1e-15);
      EXPECT_LE(q[j.coordinate + k], j.upper + 1e-15);
    }
}

TEST(CableKinematics, TheNearestEvenSplitRefusesLengthChangesOfTheWrongCountOrNotFinite) {
  const auto& model = default_robot();
  EXPECT_THAT([&] { even_split_nearest_length_changes(model, VectorX::Zero(3)); },
              testing::ThrowsMessage<InvalidArgument>(testing::HasSubstr("expected 29 cable length changes, got 3")));
  EXPECT_THAT([&] { even_split_nearest_length_changes(model, VectorX::Zero(29), VectorX::Ones(2)); },
              testing::ThrowsMessage<InvalidArgument>(testing::HasSubstr("expected 29 cable weights, got 2")));
  VectorX dL = VectorX::Zero(29);
  dL[4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT([&] { even_split_nearest_length_changes(model, dL); },
              testing::ThrowsMessage<InvalidArgument>(testing::HasSubstr("must be finite")));
}

}  // namespace
}  // namespace slender::kinematics
