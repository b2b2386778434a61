// Tests ii–iv: the arithmetic on hand-made data with known answers, the predictions' invariants,
// and every way a measurement can fail to fit its experiment.
#include "slender/calibration/experiments.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/model/mounting.hpp"
#include "test_support.hpp"

namespace slender::calibration {
namespace {

using ::testing::HasSubstr;
constexpr double kPi = std::numbers::pi;

/// Throws InvalidArgument whose message contains every part.
template <typename F>
void expect_invalid(F&& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const InvalidArgument& e) {
    for (const auto& p : parts) EXPECT_THAT(e.what(), HasSubstr(p));
  }
}

// ---------------------------------------------------------------------------------------------
// The paper's radius measure on exact data

std::vector<PlanarPoint> circle_points(PlanarPoint c, double r, const std::vector<double>& angles) {
  std::vector<PlanarPoint> p;
  for (double a : angles) p.push_back(c + r * PlanarPoint(std::cos(a), std::sin(a)));
  return p;
}

TEST(CircleFromNormals, ExactCircleGivesItsCentreAndRadius) {
  const PlanarPoint c(0.61, 0.03);
  const double r = 0.56414;
  const std::vector<double> angles{2.0, 2.1, 2.3, 2.35, 2.6, 2.9};
  const auto p = circle_points(c, r, angles);
  std::vector<PlanarPoint> inward, outward;
  for (const auto& q : p) {
    inward.push_back((c - q).normalized());
    outward.push_back(7.0 * (q - c));  // any length, either sense
  }
  for (const auto* normals : {&inward, &outward}) {
    const CircleFit f = fit_circle_from_normals(p, *normals);
    EXPECT_NEAR(f.center.x(), c.x(), 1e-12);
    EXPECT_NEAR(f.center.y(), c.y(), 1e-12);
    EXPECT_NEAR(f.radius, r, 1e-12);
    EXPECT_NEAR(f.radius_spread, 0.0, 1e-12);
    EXPECT_NEAR(f.rms_line_distance, 0.0, 1e-12);
    ASSERT_EQ(f.distances.size(), p.size());
  }
}

TEST(CircleFromNormals, KnownLinesMeetInTheLeastSquaresPoint) {
  // A frame's normal is the direction of its line: line i runs through p_i along n_i. Three lines:
  // x = 0, y = 0 and x = 2. The point minimising the squared distances is (1, 0): distances 1, 0, 1.
  const std::vector<PlanarPoint> p{{0, 5}, {3, 0}, {2, -1}};
  const std::vector<PlanarPoint> n{{0, 1}, {1, 0}, {0, 1}};
  const CircleFit f = fit_circle_from_normals(p, n);
  EXPECT_NEAR(f.center.x(), 1.0, 1e-12);
  EXPECT_NEAR(f.center.y(), 0.0, 1e-12);
  EXPECT_NEAR(f.rms_line_distance, std::sqrt(2.0 / 3.0), 1e-12);
  EXPECT_NEAR(f.distances[0], std::hypot(1.0, 5.0), 1e-12);
}

TEST(CircleFromNormals, RefusesParallelNormalsAndBadSizes) {
  expect_invalid([] { fit_circle_from_normals({{0, 0}, {1, 0}, {2, 0}}, {{0, 1}, {0, 1}, {0, -2}}); },
                 {"parallel", "straight arm"});
  expect_invalid([] { fit_circle_from_normals({{0, 0}}, {{0, 1}}); }, {"at least two lines, got 1"});
  expect_invalid([] { fit_circle_from_normals({{0, 0}, {1, 0}}, {{0, 1}}); }, {"2 points but 1 normals"});
  expect_invalid([] { fit_circle_from_normals({{0, 0}, {1, 0}}, {{0, 1}, {0, 0}}); }, {"line 2 has no direction"});
}

TEST(SectionCurvatures, FramesOnACircleGiveItsCurvatureWithSign) {
  const double r = 0.25;
  std::vector<PlanarFrame> ccw, cw;
  for (int i = 0; i < 5; ++i) {
    const double a = 0.1 + 0.3 * i * i * 0.2;  // uneven spacing: the formula is exact for any arc
    PlanarFrame f;
    f.position = r * PlanarPoint(std::cos(a), std::sin(a));
    f.heading = a + kPi / 2;  // tangent of a counter-clockwise circle
    ccw.push_back(f);
    f.position.y() = -f.position.y();
    f.heading = -f.heading;
    cw.push_back(f);
  }
  for (double k : section_curvatures(ccw)) EXPECT_NEAR(k, 1.0 / r, 1e-12);
  for (double k : section_curvatures(cw)) EXPECT_NEAR(k, -1.0 / r, 1e-12);
  // A straight run has zero curvature.
  std::vector<PlanarFrame> line(3);
  line[1].position = {0.05, 0};
  line[2].position = {0.1, 0};
  for (double k : section_curvatures(line)) EXPECT_NEAR(k, 0.0, 1e-15);
  line[2].position = line[1].position;
  expect_invalid([&] { section_curvatures(line); }, {"frames 1 and 2 coincide"});
}

TEST(ErrorSummary, MeanAndMax) {
  const auto s = summarize_errors({1.0, 3.0, 2.0});
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.max, 3.0);
  EXPECT_EQ(s.count, 3);
  EXPECT_EQ(summarize_errors({}).count, 0);
}

// ---------------------------------------------------------------------------------------------
// Test ii

model::RobotModel section_model(const SectionTestOptions& o = {}) {
  return model::RobotModel::compile(section_test_robot(test::default_robot().description(), o, model::test_rig_base()));
}

const SectionPrediction& default_section_prediction() {
  static const SectionPrediction p = predict_section_test(section_model(), SectionTestOptions{});
  return p;
}

TEST(SectionTest, TheRigRobotIsOneShortSectionWithOneCable) {
  const auto m = section_model();
  EXPECT_EQ(m.section_count(), 1);
  EXPECT_EQ(m.joint_count(), 8);
  EXPECT_EQ(m.cable_count(), 1);
  EXPECT_EQ(m.cables().front().name, "s1+");
  EXPECT_DOUBLE_EQ(m.cables().front().pretension, 0.0);
  EXPECT_NEAR(m.sections().front().length, 0.054, 1e-15);
  // Base axis along world +Y, +y of the base up.
  EXPECT_NEAR(m.X_WB().linear().col(2).y(), 1.0, 1e-12);
  EXPECT_NEAR(m.X_WB().linear().col(1).z(), 1.0, 1e-12);

  SectionTestOptions o;
  o.cable = "s9-";
  expect_invalid([&] { section_model(o); }, {"cable 's9-' actuates section 9, not section 1"});
  o.cable = "nope";
  expect_invalid([&] { section_model(o); }, {"no cable 'nope'"});
  o = {};
  o.steps = 0;
  expect_invalid([&] { o.validate(); }, {"steps must be 1–1000, got 0"});
  o = {};
  o.payload_masses = {0.0, 0.0};
  expect_invalid([&] { o.validate(); }, {"payload 0 g is given twice"});
}

TEST(SectionTest, BendsFromStraightToTheInterlockedQuarterCircle) {
  const auto& p = default_section_prediction();
  ASSERT_TRUE(p.is_predicted()) << p.message;
  EXPECT_EQ(p.disk_count, 9);
  ASSERT_EQ(p.runs.size(), 2u);
  EXPECT_NEAR(p.runs[1].payload_mass, 0.0908, 1e-12);
  for (const auto& run : p.runs) {
    ASSERT_EQ(run.steps.size(), 10u);
    EXPECT_DOUBLE_EQ(run.steps.front().bend, 0.0);
    EXPECT_NEAR(run.steps.back().bend, kPi / 2, 1e-15);
    for (const auto& s : run.steps) {
      EXPECT_NEAR(s.joint_angles.sum(), s.bend, 1e-9);  // the section sum is the commanded bend
      EXPECT_NEAR(s.disks.front().norm(), 0.0, 1e-15);  // the base disk is the origin
      EXPECT_GT(s.cable_tension, 0.0);
    }
    // At 90° every joint rests on its 11.25° interlock: the disks lie on a quarter circle of radius
    // L/(π/2), the end disk at (r, r).
    const double r = 0.054 / (kPi / 2);
    const auto& last = run.steps.back();
    EXPECT_NEAR(last.disks.back().x(), r, 1e-9);
    EXPECT_NEAR(last.disks.back().y(), r, 1e-9);
    for (const auto& d : last.disks) EXPECT_NEAR((d - PlanarPoint(0, r)).norm(), r, 1e-9);
  }
  // The payload needs more tension at every step.
  for (size_t k = 0; k < p.runs[0].steps.size(); ++k)
    EXPECT_GT(p.runs[1].steps[k].cable_tension, p.runs[0].steps[k].cable_tension);
  EXPECT_NE(p.find_run(0.0908), nullptr);
  EXPECT_EQ(p.find_run(0.05), nullptr);
}

TEST(SectionTest, AFailedSolveIsAFailedPredictionNotAResult) {
  SectionTestOptions o;
  o.payload_masses = {0.0, 20.0};  // 20 kg on a 54 mm section: beyond the cable's rated load
  const auto p = predict_section_test(section_model(o), o);
  EXPECT_FALSE(p.is_predicted());
  EXPECT_THAT(p.message, HasSubstr("test ii, payload 20000 g, step "));  // which step fails is the solver's business
  expect_invalid([&] { compare_section_test(p, SectionMeasurement{}); }, {"failed prediction"});
}

/// The prediction as a measurement (every disk 1..8 of every step of every payload).
SectionMeasurement as_measurement(const SectionPrediction& p) {
  std::mt19937_64 rng(1);
  auto m = synthetic_section_measurement(p, 0.0, rng);
  m.source = "ii.csv";
  return m;
}

TEST(SectionTest, AMeasurementEqualToThePredictionHasZeroError) {
  const auto& p = default_section_prediction();
  const auto m = as_measurement(p);
  ASSERT_EQ(m.samples.size(), 2u * 10u * 8u);
  const auto c = compare_section_test(p, m);
  EXPECT_EQ(c.overall.count, 160);
  EXPECT_DOUBLE_EQ(c.overall.max, 0.0);
  ASSERT_EQ(c.runs.size(), 2u);
  ASSERT_EQ(c.steps.size(), 20u);
  for (const auto& s : c.steps) EXPECT_DOUBLE_EQ(s.error.max, 0.0);
}

TEST(SectionTest, KnownOffsetsGiveKnownErrors) {
  const auto& p = default_section_prediction();
  auto m = as_measurement(p);
  // Payload 0, step 3: disk 1 off by (3, 4) mm, disk 2 by (0, 1) mm; payload 90.8 g untouched.
  for (auto& s : m.samples)
    if (s.payload_mass == 0.0 && s.step == 3) {
      if (s.disk == 1) s.position += PlanarPoint(0.003, 0.004);
      if (s.disk == 2) s.position += PlanarPoint(0.0, 0.001);
    }
  const auto c = compare_section_test(p, m);
  EXPECT_NEAR(c.overall.max, 0.005, 1e-12);
  EXPECT_NEAR(c.overall.mean, 0.006 / 160, 1e-12);
  EXPECT_NEAR(c.runs[0].error.mean, 0.006 / 80, 1e-12);
  EXPECT_NEAR(c.runs[1].error.max, 0.0, 1e-12);
  EXPECT_NEAR(c.percent(c.overall.max), 100.0 * 0.005 / 0.054, 1e-9);
  const auto& step3 = c.steps[3];
  EXPECT_EQ(step3.step, 3);
  EXPECT_NEAR(step3.error.mean, 0.006 / 8, 1e-12);
  EXPECT_NEAR(step3.error.max, 0.005, 1e-12);
}

TEST(SectionTest, EveryMismatchedMeasurementIsRefusedNamingTheRow) {
  const auto& p = default_section_prediction();
  const auto good = as_measurement(p);
  auto row_of = [&](int payload_step_disk_index) { return good.samples[payload_step_disk_index].row; };

  auto m = good;
  m.samples[5].payload_mass = 0.05;
  expect_invalid([&] { compare_section_test(p, m); },
                 {"ii.csv: row " + std::to_string(row_of(5)), "payload 50 g is not one of the experiment's payloads (0, 90.8 g)"});
  m = good;
  m.samples[7].step = 12;
  expect_invalid([&] { compare_section_test(p, m); },
                 {"row " + std::to_string(row_of(7)), "step 12 is outside the experiment's steps 0–9"});
  m = good;
  m.samples[2].disk = 9;
  expect_invalid([&] { compare_section_test(p, m); }, {"disk 9 is outside 0–8"});
  m = good;
  m.samples[3].disk = m.samples[2].disk;
  expect_invalid([&] { compare_section_test(p, m); },
                 {"row " + std::to_string(row_of(3)), "repeats row " + std::to_string(row_of(2))});
  m = good;
  m.samples[9].bend = units::deg_to_rad(12.0);  // step 1 is at 10°
  expect_invalid([&] { compare_section_test(p, m); }, {"bend 12° is not step 1's commanded bend 10°"});

  // The wrong number of steps: a file of steps 0–7 for an experiment of 0–9.
  m = good;
  std::erase_if(m.samples, [](const SectionSample& s) { return s.step > 7 && s.payload_mass == 0.0; });
  expect_invalid([&] { compare_section_test(p, m); },
                 {"ii.csv: payload 0 g: 8 of the experiment's 10 steps (0–9) measured; missing steps 8, 9"});
  // A step with a disk missing.
  m = good;
  std::erase_if(m.samples, [](const SectionSample& s) { return s.step == 4 && s.disk == 6 && s.payload_mass > 0; });
  expect_invalid([&] { compare_section_test(p, m); }, {"payload 90.8 g, step 4: disk 6 missing"});
  expect_invalid([&] { compare_section_test(p, SectionMeasurement{"empty.csv", {}, {}}); },
                 {"empty.csv: no measured disk centres"});

  // A measurement of one payload only is fine; and the base disk may be given.
  m = good;
  std::erase_if(m.samples, [](const SectionSample& s) { return s.payload_mass > 0; });
  SectionSample base = m.samples.front();
  base.disk = 0;
  base.position = {0.0, 0.0};
  m.samples.push_back(base);
  const auto c = compare_section_test(p, m);
  EXPECT_EQ(c.runs.size(), 1u);
  EXPECT_EQ(c.overall.count, 81);
  EXPECT_EQ(measured_steps(good), 9);
  EXPECT_EQ(measured_payloads(good).size(), 2u);
}

// ---------------------------------------------------------------------------------------------
// Test iii

const model::RobotModel& rig_robot() {
  static const model::RobotModel m = model::remount(test::default_robot(), model::test_rig_base());
  return m;
}

const CcPrediction& default_cc_prediction() {
  static const CcPrediction p = predict_cc_test(rig_robot(), CcTestOptions{});
  return p;
}

TEST(CcTest, PredictsEverySectionFrameAndTheRadius) {
  const auto& p = default_cc_prediction();
  ASSERT_TRUE(p.is_predicted()) << p.message;
  ASSERT_EQ(p.cc.frames.size(), 14u);
  ASSERT_TRUE(p.has_straight);
  ASSERT_EQ(p.straight.frames.size(), 14u);
  EXPECT_NEAR(p.cc.frames[0].position.norm(), 0.0, 1e-15);
  // Headings: section 1 at +90°, then −L/R per section (the section sums are exact).
  const double step = 0.055 / 0.56414;
  EXPECT_NEAR(p.cc.frames[1].heading, kPi / 2, 1e-9);
  for (int i = 2; i <= 13; ++i) EXPECT_NEAR(p.cc.frames[i].heading, kPi / 2 - (i - 1) * step, 1e-8) << i;
  // Straight: every heading 0, every frame ~ one section further along y.
  for (int i = 1; i <= 13; ++i) EXPECT_NEAR(p.straight.frames[i].heading, 0.0, 1e-9);
  EXPECT_NEAR(p.straight.frames[13].position.x(), 0.715, 0.005);
  // The radius measure of the model's C is close to the commanded radius; each C section's
  // curvature is close to −1/R.
  EXPECT_NEAR(p.circle.radius, 0.56414, 0.005);
  ASSERT_EQ(p.curvatures.size(), 13u);
  EXPECT_GT(p.curvatures[0], 20.0);  // section 1: about 1/35 mm
  for (int i = 1; i < 13; ++i) EXPECT_NEAR(p.curvatures[i], -1.0 / 0.56414, 0.02) << "section " << i + 1;
}

CcMeasurement cc_as_measurement(const CcPrediction& p) {
  std::mt19937_64 rng(1);
  auto m = synthetic_cc_measurement(p, 0.0, 0.0, rng);
  m.source = "iii.csv";
  return m;
}

TEST(CcTest, AMeasurementEqualToThePredictionHasZeroErrorAndTheModelRadius) {
  const auto& p = default_cc_prediction();
  const auto m = cc_as_measurement(p);
  ASSERT_EQ(m.samples.size(), 26u);
  const auto c = compare_cc_test(p, m);
  EXPECT_TRUE(c.has_straight);
  EXPECT_DOUBLE_EQ(c.cc_error.max, 0.0);
  EXPECT_DOUBLE_EQ(c.straight_error.max, 0.0);
  EXPECT_NEAR(c.measured_radius, c.model_radius, 1e-12);
  EXPECT_NEAR(c.radius_difference_percent, 0.0, 1e-9);
  ASSERT_EQ(c.measured_curvatures.size(), 13u);
  for (int i = 0; i < 13; ++i) EXPECT_NEAR(c.measured_curvatures[i], p.curvatures[i], 1e-9);
}

TEST(CcTest, AMeasuredExactCircleGivesItsRadius) {
  // Frames 2–13 on a circle of radius 558.37 mm (the paper's measured radius), with their normals
  // through its centre; frames 0 and 1 as predicted.
  const auto& p = default_cc_prediction();
  CcMeasurement m;
  m.source = "circle.csv";
  const double r = 0.55837;
  const PlanarPoint centre(0.6, 0.03);
  int row = 2;
  for (int f = 1; f <= 13; ++f) {
    CcSample s;
    s.row = row++;
    s.frame = f;
    if (f == 1) {
      s.position = p.cc.frames[1].position;
      s.heading = p.cc.frames[1].heading;
    } else {
      const double a = kPi - 0.1 * (f - 2) - 0.3;  // angle of the frame seen from the centre
      s.position = centre + r * PlanarPoint(std::cos(a), std::sin(a));
      s.heading = a - kPi / 2;  // clockwise tangent
    }
    m.samples.push_back(s);
  }
  const auto c = compare_cc_test(p, m);
  EXPECT_FALSE(c.has_straight);
  EXPECT_NEAR(c.measured_radius, r, 1e-12);
  EXPECT_NEAR(c.measured_circle.center.x(), centre.x(), 1e-12);
  EXPECT_NEAR(c.radius_difference_percent, 100.0 * (r - p.circle.radius) / p.circle.radius, 1e-9);
  for (int i = 2; i < 13; ++i) EXPECT_NEAR(c.measured_curvatures[i], -1.0 / r, 1e-9);
}

TEST(CcTest, EveryMismatchedMeasurementIsRefusedNamingTheRow) {
  const auto& p = default_cc_prediction();
  const auto good = cc_as_measurement(p);
  auto m = good;
  m.samples[4].frame = 14;
  expect_invalid([&] { compare_cc_test(p, m); },
                 {"iii.csv: row " + std::to_string(good.samples[4].row), "frame 14 is outside 0–13"});
  m = good;
  m.samples[20].frame = m.samples[19].frame;
  expect_invalid([&] { compare_cc_test(p, m); }, {"repeats row " + std::to_string(good.samples[19].row), "C-c pose"});
  m = good;
  std::erase_if(m.samples, [](const CcSample& s) { return s.shape == TestShape::Cc; });
  expect_invalid([&] { compare_cc_test(p, m); }, {"iii.csv: no C-c pose (pose 1) rows"});
  m = good;
  std::erase_if(m.samples, [](const CcSample& s) { return s.shape == TestShape::Straight && s.frame >= 12; });
  expect_invalid([&] { compare_cc_test(p, m); }, {"straight pose: frames 12, 13 missing"});

  CcTestOptions o;
  o.straight = false;
  auto no_straight = p;
  no_straight.has_straight = false;
  expect_invalid([&] { compare_cc_test(no_straight, good); }, {"a straight-pose row, but the straight pose was not predicted"});
  o.first_circle_section = 13;
  expect_invalid([&] { predict_cc_test(rig_robot(), o); }, {"fewer than two frames"});
  o = {};
  o.radius = -1;
  expect_invalid([&] { o.validate(); }, {"radius must be positive"});
}

// ---------------------------------------------------------------------------------------------
// Test iv

const StiffnessPrediction& straight_stiffness() {
  static const StiffnessPrediction p = [] {
    StiffnessTestOptions o;
    o.shapes = {TestShape::Straight};
    o.holds = {statics::Hold::Displacement};
    o.payload_masses = {0.0, 0.0454, 0.0908};
    return predict_stiffness_test(rig_robot(), o);
  }();
  return p;
}

TEST(StiffnessTest, DeflectionGrowsWithThePayloadFromZero) {
  const auto& p = straight_stiffness();
  ASSERT_TRUE(p.is_predicted()) << p.message;
  const auto* c = p.find(TestShape::Straight, statics::Hold::Displacement);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(p.find(TestShape::Cc, statics::Hold::Displacement), nullptr);
  ASSERT_EQ(c->points.size(), 3u);
  EXPECT_NEAR(c->points[0].deflection, 0.0, 1e-9);
  EXPECT_GT(c->points[1].deflection, 1e-3);
  EXPECT_GT(c->points[2].deflection, c->points[1].deflection);
  EXPECT_LT(c->points[2].displacement.y(), 0.0);  // the tool goes down
  EXPECT_NEAR(c->points[2].displacement.norm(), c->points[2].deflection, 1e-3);  // nearly in the plane
}

TEST(StiffnessTest, ComparesAgainstTheDisplacementHold) {
  const auto& p = straight_stiffness();
  std::mt19937_64 rng(5);
  auto m = synthetic_stiffness_measurement(p, 0.0, rng);
  m.source = "iv.csv";
  ASSERT_EQ(m.samples.size(), 2u);  // the loaded points
  auto c = compare_stiffness_test(p, m);
  EXPECT_NEAR(c.error.max, 0.0, 1e-15);
  m.samples[1].deflection += 0.002;
  c = compare_stiffness_test(p, m);
  EXPECT_NEAR(c.residuals[1], 0.002, 1e-12);
  EXPECT_NEAR(c.error.mean, 0.001, 1e-12);
  EXPECT_NEAR(c.straight_error.max, 0.002, 1e-12);
  EXPECT_EQ(c.cc_error.count, 0);
  EXPECT_EQ(measured_payloads(m).size(), 3u);  // 0 added

  auto bad = m;
  bad.samples[0].payload_mass = 0.1362;
  expect_invalid([&] { compare_stiffness_test(p, bad); },
                 {"iv.csv: row " + std::to_string(m.samples[0].row), "payload 136.2 g is not one of the experiment's payloads (0, 45.4, 90.8 g)"});
  bad = m;
  bad.samples[1].payload_mass = bad.samples[0].payload_mass;
  expect_invalid([&] { compare_stiffness_test(p, bad); }, {"repeats row " + std::to_string(m.samples[0].row)});
  bad = m;
  bad.samples[0].shape = TestShape::Cc;
  expect_invalid([&] { compare_stiffness_test(p, bad); }, {"no displacement-hold C-c curve"});
  StiffnessTestOptions o;
  o.payload_masses = {0.0, -0.1};
  expect_invalid([&] { o.validate(); }, {"payload must be zero or positive"});
}

// ---------------------------------------------------------------------------------------------
// Synthetic data

TEST(Synthetic, StandardNormalIsReproducibleAndStandard) {
  std::mt19937_64 a(42), b(42);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(standard_normal(a), standard_normal(b));
  std::mt19937_64 rng(7);
  double sum = 0, sq = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = standard_normal(rng);
    sum += x;
    sq += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.03);
  EXPECT_NEAR(sq / n, 1.0, 0.03);
}

TEST(Synthetic, NoiseHasTheStatedSize) {
  const auto& p = default_section_prediction();
  std::mt19937_64 rng(3);
  const auto m = synthetic_section_measurement(p, 1e-4, rng);
  const auto c = compare_section_test(p, m);
  double sq = 0;
  for (const auto& r : c.residuals) sq += r.squaredNorm();
  EXPECT_NEAR(std::sqrt(sq / (2.0 * static_cast<double>(c.residuals.size()))), 1e-4, 0.15e-4);
  expect_invalid([&] { synthetic_section_measurement(p, -1.0, rng); }, {"noise must be zero or positive"});
}

}  // namespace
}  // namespace slender::calibration
