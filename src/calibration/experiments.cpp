#include "slender/calibration/experiments.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/kinematics/forward_kinematics.hpp"
#include "slender/statics/solvers.hpp"

namespace slender::calibration {

namespace {

/// Payloads closer than this are one payload [kg] (0.1 mg).
constexpr double kPayloadTolerance = 1e-7;
/// A stated bend closer than this to a step's commanded bend is that step's [rad] (0.001°).
constexpr double kBendTolerance = units::deg_to_rad(1e-3);

std::string where(const std::string& source, const std::string& what) {
  return source.empty() ? what : fmt::format("{}: {}", source, what);
}

std::string row_text(const std::string& source, int row) { return where(source, fmt::format("row {}", row)); }

std::string grams(double kg) { return fmt::format("{:g} g", units::kg_to_g(kg)); }

std::string grams_list(const std::vector<double>& kg) {
  std::string s;
  for (size_t i = 0; i < kg.size(); ++i) s += (i ? ", " : "") + fmt::format("{:g}", units::kg_to_g(kg[i]));
  return s + " g";
}

std::string int_list(const std::vector<int>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s;
}

/// Index of the payload within kPayloadTolerance, or -1.
int find_payload(const std::vector<double>& payloads, double m) {
  for (size_t i = 0; i < payloads.size(); ++i)
    if (std::abs(payloads[i] - m) <= kPayloadTolerance) return static_cast<int>(i);
  return -1;
}

std::vector<double> distinct_sorted(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v)
    if (out.empty() || x - out.back() > kPayloadTolerance) out.push_back(x);
  return out;
}

double wrap_angle(double a) { return std::remainder(a, 2.0 * units::kPi); }

void check_payloads(const std::vector<double>& payloads, const char* what) {
  if (payloads.empty()) throw InvalidArgument(fmt::format("{}: no payload given", what));
  for (size_t i = 0; i < payloads.size(); ++i) {
    if (!(payloads[i] >= 0) || !std::isfinite(payloads[i]))
      throw InvalidArgument(fmt::format("{}: payload must be zero or positive, got {} kg", what, payloads[i]));
    for (size_t k = 0; k < i; ++k)
      if (std::abs(payloads[i] - payloads[k]) <= kPayloadTolerance)
        throw InvalidArgument(fmt::format("{}: payload {} is given twice", what, grams(payloads[i])));
  }
}

std::vector<Isometry3> disk_frames(const model::RobotModel& model, const VectorX& q) {
  return kinematics::forward(model, q).X_WD;
}

}  // namespace

PlanarPoint bending_plane_vector(const model::RobotModel& model, const Vector3& v_W) {
  // The plane's axes are the base's: z (its axis) and y (the way a positive bend goes). On the
  // vertical rig they are world +Y and +Z, as they always were; on the horizontal rig +Y and +X.
  const Matrix3& R_WB = model.X_WB().linear();
  return {R_WB.col(2).dot(v_W), R_WB.col(1).dot(v_W)};
}

PlanarPoint to_bending_plane(const model::RobotModel& model, const Vector3& p_W) {
  return bending_plane_vector(model, p_W - model.X_WB().translation());
}

PlanarFrame planar_frame(const model::RobotModel& model, const Isometry3& X_WD) {
  PlanarFrame f;
  f.position = to_bending_plane(model, X_WD.translation());
  const PlanarPoint z = bending_plane_vector(model, X_WD.linear().col(2));
  const PlanarPoint n = bending_plane_vector(model, X_WD.linear().col(1));
  f.heading = std::atan2(z.y(), z.x());
  f.normal = n.norm() > 1e-9 ? PlanarPoint(n.normalized()) : PlanarPoint(-std::sin(f.heading), std::cos(f.heading));
  return f;
}

ErrorSummary summarize_errors(const std::vector<double>& errors) {
  ErrorSummary s;
  s.count = static_cast<int>(errors.size());
  for (double e : errors) {
    s.mean += e;
    s.max = std::max(s.max, e);
  }
  if (s.count > 0) s.mean /= s.count;
  return s;
}

const char* to_string(TestShape shape) { return shape == TestShape::Straight ? "straight" : "cc"; }

// ---------------------------------------------------------------------------------------------
// Test ii

void SectionTestOptions::validate() const {
  if (!(section_length > 0) || !std::isfinite(section_length))
    throw InvalidArgument(fmt::format("test ii: section length must be positive, got {} m", section_length));
  if (steps < 1 || steps > 1000) throw InvalidArgument(fmt::format("test ii: steps must be 1–1000, got {}", steps));
  if (!(final_bend > 0) || !std::isfinite(final_bend))
    throw InvalidArgument(fmt::format("test ii: final bend must be positive, got {} rad", final_bend));
  check_payloads(payload_masses, "test ii");
  solver.validate();
}

model::RobotDescription section_test_robot(const model::RobotDescription& robot, const SectionTestOptions& options,
                                           const model::PoseDescription& base) {
  options.validate();
  if (robot.sections.empty()) throw InvalidArgument("test ii: the robot has no sections");
  const auto cable = std::find_if(robot.cables.begin(), robot.cables.end(),
                                  [&](const model::CableDescription& c) { return c.name == options.cable; });
  if (cable == robot.cables.end())
    throw InvalidArgument(fmt::format("test ii: the robot has no cable '{}'", options.cable));
  if (cable->section != 0)
    throw InvalidArgument(fmt::format("test ii: cable '{}' actuates section {}, not section 1", options.cable,
                                      cable->section + 1));
  model::RobotDescription d = robot;
  d.name = robot.name + " test-ii section";
  d.summary = fmt::format("Section 1 of {} at {:g} mm with cable {} only (paper test ii)", robot.name,
                          units::m_to_mm(options.section_length), options.cable);
  d.sections = {robot.sections.front()};
  d.sections.front().length = options.section_length;
  d.cables = {*cable};
  d.cables.front().pretension = 0.0;
  d.tool = model::PoseDescription{};
  d.tool_mass = 0.0;
  d.base = base;
  return d;
}

const SectionRun* SectionPrediction::find_run(double payload_mass) const {
  for (const auto& r : runs)
    if (std::abs(r.payload_mass - payload_mass) <= kPayloadTolerance) return &r;
  return nullptr;
}

SectionPrediction predict_section_test(const model::RobotModel& model, const SectionTestOptions& options) {
  options.validate();
  if (model.section_count() != 1)
    throw InvalidArgument(fmt::format("test ii needs a one-section robot, got {} sections", model.section_count()));
  if (model.sections().front().dof != 1)
    throw InvalidArgument("test ii needs a 1-DoF (body) section");
  const int cable = model.find_cable(options.cable);
  if (cable < 0) throw InvalidArgument(fmt::format("test ii: the robot has no cable '{}'", options.cable));
  const auto directions = statics::uniform_directions(model, options.friction);

  SectionPrediction p;
  p.section_length = model.sections().front().length;
  p.disk_count = model.joint_count() + 1;
  for (double m : options.payload_masses) {
    SectionRun run;
    run.payload_mass = m;
    statics::Load load;
    load.payload_mass = m;
    statics::StaticsResult previous;
    for (int k = 0; k <= options.steps; ++k) {
      kinematics::SectionConfiguration c(1);
      c[0].theta = options.bend(k);
      const auto r = statics::solve_inverse(model, c, load, directions, options.solver, k > 0 ? &previous : nullptr);
      if (r.status != statics::Status::Converged) {
        p.status = PredictionStatus::SolveFailed;
        p.message = fmt::format("test ii, payload {}, step {} ({:g}°): {}", grams(m), k, units::rad_to_deg(c[0].theta),
                                r.brief_report());
        return p;
      }
      SectionStep step;
      step.step = k;
      step.bend = c[0].theta;
      for (const auto& X : disk_frames(model, r.joint_angles)) step.disks.push_back(to_bending_plane(model, X.translation()));
      step.cable_tension = r.tensions[cable];
      step.cable_displacement = r.displacements[cable];
      step.joint_angles = r.joint_angles;
      run.steps.push_back(std::move(step));
      previous = r;
    }
    p.runs.push_back(std::move(run));
  }
  p.status = PredictionStatus::Predicted;
  return p;
}

int measured_steps(const SectionMeasurement& measurement) {
  int n = 0;
  for (const auto& s : measurement.samples) n = std::max(n, s.step);
  return n;
}

std::vector<double> measured_payloads(const SectionMeasurement& measurement) {
  std::vector<double> v;
  for (const auto& s : measurement.samples) v.push_back(s.payload_mass);
  return distinct_sorted(v);
}

SectionComparison compare_section_test(const SectionPrediction& prediction, const SectionMeasurement& m) {
  if (!prediction.is_predicted()) throw InvalidArgument("test ii: cannot compare with a failed prediction: " + prediction.message);
  if (m.samples.empty()) throw InvalidArgument(where(m.source, "no measured disk centres"));
  std::vector<double> run_payloads;
  for (const auto& r : prediction.runs) run_payloads.push_back(r.payload_mass);

  // Validate each row and index them by (run, step, disk).
  std::map<std::tuple<int, int, int>, int> seen;  // → row
  std::vector<int> run_of(m.samples.size());
  for (size_t i = 0; i < m.samples.size(); ++i) {
    const SectionSample& s = m.samples[i];
    const int run = find_payload(run_payloads, s.payload_mass);
    if (run < 0)
      throw InvalidArgument(fmt::format("{}: payload {} is not one of the experiment's payloads ({})",
                                        row_text(m.source, s.row), grams(s.payload_mass), grams_list(run_payloads)));
    const int last_step = static_cast<int>(prediction.runs[run].steps.size()) - 1;
    if (s.step < 0 || s.step > last_step)
      throw InvalidArgument(fmt::format("{}: step {} is outside the experiment's steps 0–{} (0° to {:g}° in {} steps)",
                                        row_text(m.source, s.row), s.step, last_step,
                                        units::rad_to_deg(prediction.runs[run].steps.back().bend), last_step));
    if (s.disk < 0 || s.disk >= prediction.disk_count)
      throw InvalidArgument(fmt::format("{}: disk {} is outside 0–{} (0 is the base disk)", row_text(m.source, s.row),
                                        s.disk, prediction.disk_count - 1));
    const double bend = prediction.runs[run].steps[s.step].bend;
    if (std::isfinite(s.bend) && std::abs(s.bend - bend) > kBendTolerance)
      throw InvalidArgument(fmt::format("{}: bend {:g}° is not step {}'s commanded bend {:g}°", row_text(m.source, s.row),
                                        units::rad_to_deg(s.bend), s.step, units::rad_to_deg(bend)));
    const auto [it, inserted] = seen.emplace(std::make_tuple(run, s.step, s.disk), s.row);
    if (!inserted)
      throw InvalidArgument(fmt::format("{}: repeats row {} (payload {}, step {}, disk {})", row_text(m.source, s.row),
                                        it->second, grams(s.payload_mass), s.step, s.disk));
    run_of[i] = run;
  }

  // Every measured payload: every step, every disk 1..n.
  std::set<int> measured_runs(run_of.begin(), run_of.end());
  for (int run : measured_runs) {
    const int last_step = static_cast<int>(prediction.runs[run].steps.size()) - 1;
    std::vector<int> missing_steps;
    for (int k = 0; k <= last_step; ++k) {
      bool any = false;
      for (int d = 0; d < prediction.disk_count && !any; ++d) any = seen.count({run, k, d}) > 0;
      if (!any) missing_steps.push_back(k);
    }
    if (!missing_steps.empty())
      throw InvalidArgument(where(
          m.source, fmt::format("payload {}: {} of the experiment's {} steps (0–{}) measured; missing step{} {} — give "
                                "every step, or set the step count to the file's",
                                grams(prediction.runs[run].payload_mass), last_step + 1 - missing_steps.size(),
                                last_step + 1, last_step, missing_steps.size() > 1 ? "s" : "", int_list(missing_steps))));
    for (int k = 0; k <= last_step; ++k) {
      std::vector<int> missing;
      for (int d = 1; d < prediction.disk_count; ++d)
        if (!seen.count({run, k, d})) missing.push_back(d);
      if (!missing.empty())
        throw InvalidArgument(where(m.source, fmt::format("payload {}, step {}: disk{} {} missing",
                                                          grams(prediction.runs[run].payload_mass), k,
                                                          missing.size() > 1 ? "s" : "", int_list(missing))));
    }
  }

  SectionComparison c;
  c.section_length = prediction.section_length;
  std::map<std::pair<int, int>, std::vector<double>> per_step;
  std::map<int, std::vector<double>> per_run;
  for (size_t i = 0; i < m.samples.size(); ++i) {
    const SectionSample& s = m.samples[i];
    const PlanarPoint r = s.position - prediction.runs[run_of[i]].steps[s.step].disks[s.disk];
    c.residuals.push_back(r);
    c.errors.push_back(r.norm());
    per_step[{run_of[i], s.step}].push_back(r.norm());
    per_run[run_of[i]].push_back(r.norm());
  }
  for (const auto& [key, errors] : per_step) {
    const auto& run = prediction.runs[key.first];
    c.steps.push_back({run.payload_mass, key.second, run.steps[key.second].bend, summarize_errors(errors)});
  }
  for (const auto& [run, errors] : per_run) c.runs.push_back({prediction.runs[run].payload_mass, summarize_errors(errors)});
  c.overall = summarize_errors(c.errors);
  return c;
}

// ---------------------------------------------------------------------------------------------
// Test iii

CircleFit fit_circle_from_normals(const std::vector<PlanarPoint>& points, const std::vector<PlanarPoint>& normals) {
  if (points.size() != normals.size())
    throw InvalidArgument(fmt::format("circle fit: {} points but {} normals", points.size(), normals.size()));
  if (points.size() < 2) throw InvalidArgument(fmt::format("circle fit: needs at least two lines, got {}", points.size()));
  Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  std::vector<Eigen::Matrix2d> projectors;
  for (size_t i = 0; i < points.size(); ++i) {
    if (!(normals[i].norm() > 1e-12) || !points[i].allFinite() || !normals[i].allFinite())
      throw InvalidArgument(fmt::format("circle fit: line {} has no direction or a non-finite value", i + 1));
    const PlanarPoint n = normals[i].normalized();
    const Eigen::Matrix2d P = Eigen::Matrix2d::Identity() - n * n.transpose();
    projectors.push_back(P);
    A += P;
    b += P * points[i];
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(A);
  if (eig.eigenvalues()(0) <= 1e-9 * A.trace())
    throw InvalidArgument("circle fit: the normals are (nearly) parallel, so they do not intersect (a straight arm?)");
  CircleFit f;
  f.center = A.ldlt().solve(b);
  double line_sq = 0, sum = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    const double d = (points[i] - f.center).norm();
    f.distances.push_back(d);
    sum += d;
    line_sq += (projectors[i] * (f.center - points[i])).squaredNorm();
  }
  const double n = static_cast<double>(points.size());
  f.radius = sum / n;
  double var = 0;
  for (double d : f.distances) var += (d - f.radius) * (d - f.radius);
  f.radius_spread = std::sqrt(var / n);
  f.rms_line_distance = std::sqrt(line_sq / n);
  return f;
}

std::vector<double> section_curvatures(const std::vector<PlanarFrame>& frames) {
  std::vector<double> k;
  for (size_t i = 1; i < frames.size(); ++i) {
    const double chord = (frames[i].position - frames[i - 1].position).norm();
    if (!(chord > 1e-12)) throw InvalidArgument(fmt::format("curvature: frames {} and {} coincide", i - 1, i));
    k.push_back(2.0 * std::sin(0.5 * wrap_angle(frames[i].heading - frames[i - 1].heading)) / chord);
  }
  return k;
}

void CcTestOptions::validate() const {
  if (!(radius > 0) || !std::isfinite(radius))
    throw InvalidArgument(fmt::format("test iii: radius must be positive and finite, got {} m", radius));
  if (first_circle_section < 1)
    throw InvalidArgument(fmt::format("test iii: the C's first section must be 1 or more, got {}", first_circle_section));
  if (!(payload_mass >= 0) || !std::isfinite(payload_mass))
    throw InvalidArgument(fmt::format("test iii: payload must be zero or positive, got {} kg", payload_mass));
  solver.validate();
}

namespace {

/// The inverse solve of one shape and its section frames; false and a message when it fails.
bool solve_pose(const model::RobotModel& model, const kinematics::SectionConfiguration& configuration,
                const statics::Load& load, const std::vector<statics::FrictionDirection>& directions,
                const statics::Options& options, const char* what, CcPose& pose, std::string& message) {
  const auto r = statics::solve_inverse(model, configuration, load, directions, options);
  pose.report = r.brief_report();
  if (r.status != statics::Status::Converged) {
    message = fmt::format("test iii, {} shape: {}", what, r.brief_report());
    return false;
  }
  const auto X_WD = disk_frames(model, r.joint_angles);
  pose.frames.push_back(planar_frame(model, X_WD.front()));
  for (const auto& s : model.sections()) pose.frames.push_back(planar_frame(model, X_WD[s.first_joint + s.joint_count]));
  pose.joint_angles = r.joint_angles;
  pose.tensions = r.tensions;
  pose.max_tension = r.tensions.size() ? r.tensions.maxCoeff() : 0.0;
  return true;
}

CircleFit circle_of(const std::vector<PlanarFrame>& frames, int first) {
  std::vector<PlanarPoint> p, n;
  for (size_t i = static_cast<size_t>(first); i < frames.size(); ++i) {
    p.push_back(frames[i].position);
    n.push_back(frames[i].normal);
  }
  return fit_circle_from_normals(p, n);
}

}  // namespace

CcPrediction predict_cc_test(const model::RobotModel& model, const CcTestOptions& options) {
  options.validate();
  if (options.first_circle_section > model.section_count() - 1)
    throw InvalidArgument(fmt::format("test iii: the C from section {} to {} has fewer than two frames",
                                      options.first_circle_section, model.section_count()));
  const auto directions = statics::uniform_directions(model, options.friction);
  CcPrediction p;
  p.radius = options.radius;
  p.first_circle_section = options.first_circle_section;
  statics::Load load;
  load.payload_mass = options.payload_mass;
  if (!solve_pose(model, kinematics::cc_configuration(model, options.radius), load, directions, options.solver, "C-c",
                  p.cc, p.message))
    return p;
  if (options.straight) {
    if (!solve_pose(model, kinematics::straight_configuration(model), load, directions, options.solver, "straight",
                    p.straight, p.message))
      return p;
    p.has_straight = true;
  }
  p.circle = circle_of(p.cc.frames, options.first_circle_section);
  p.curvatures = section_curvatures(p.cc.frames);
  p.status = PredictionStatus::Predicted;
  return p;
}

CcComparison compare_cc_test(const CcPrediction& prediction, const CcMeasurement& m) {
  if (!prediction.is_predicted()) throw InvalidArgument("test iii: cannot compare with a failed prediction: " + prediction.message);
  const int frame_count = static_cast<int>(prediction.cc.frames.size());
  std::map<std::pair<int, int>, int> seen;  // (shape, frame) → row
  for (const auto& s : m.samples) {
    if (s.frame < 0 || s.frame >= frame_count)
      throw InvalidArgument(fmt::format("{}: frame {} is outside 0–{} (0 is the base disk, i the end of section i)",
                                        row_text(m.source, s.row), s.frame, frame_count - 1));
    if (s.shape == TestShape::Straight && !prediction.has_straight)
      throw InvalidArgument(fmt::format("{}: a straight-pose row, but the straight pose was not predicted",
                                        row_text(m.source, s.row)));
    const auto [it, inserted] = seen.emplace(std::make_pair(static_cast<int>(s.shape), s.frame), s.row);
    if (!inserted)
      throw InvalidArgument(fmt::format("{}: repeats row {} ({} pose, frame {})", row_text(m.source, s.row), it->second,
                                        s.shape == TestShape::Cc ? "C-c" : "straight", s.frame));
  }
  CcComparison c;
  for (TestShape shape : {TestShape::Cc, TestShape::Straight}) {
    const int key = static_cast<int>(shape);
    const bool any = std::any_of(seen.begin(), seen.end(), [&](const auto& e) { return e.first.first == key; });
    if (!any) {
      if (shape == TestShape::Cc) throw InvalidArgument(where(m.source, "no C-c pose (pose 1) rows"));
      continue;
    }
    std::vector<int> missing;
    for (int f = 1; f < frame_count; ++f)
      if (!seen.count({key, f})) missing.push_back(f);
    if (!missing.empty())
      throw InvalidArgument(where(m.source, fmt::format("{} pose: frame{} {} missing", shape == TestShape::Cc ? "C-c" : "straight",
                                                        missing.size() > 1 ? "s" : "", int_list(missing))));
    if (shape == TestShape::Straight) c.has_straight = true;
  }

  std::vector<double> straight_errors, cc_errors;
  c.measured_cc.assign(frame_count, PlanarFrame{});
  for (const auto& s : m.samples) {
    const CcPose& pose = s.shape == TestShape::Cc ? prediction.cc : prediction.straight;
    const PlanarPoint r = s.position - pose.frames[s.frame].position;
    c.residuals.push_back(r);
    c.errors.push_back(r.norm());
    (s.shape == TestShape::Cc ? cc_errors : straight_errors).push_back(r.norm());
    if (s.shape == TestShape::Cc) {
      PlanarFrame& f = c.measured_cc[s.frame];
      f.position = s.position;
      f.heading = s.heading;
      f.normal = PlanarPoint(-std::sin(s.heading), std::cos(s.heading));
    }
  }
  c.cc_error = summarize_errors(cc_errors);
  c.straight_error = summarize_errors(straight_errors);
  c.measured_circle = circle_of(c.measured_cc, prediction.first_circle_section);
  c.measured_curvatures = section_curvatures(c.measured_cc);
  c.model_radius = prediction.circle.radius;
  c.measured_radius = c.measured_circle.radius;
  c.radius_difference_percent = 100.0 * (c.measured_radius - c.model_radius) / c.model_radius;
  return c;
}

// ---------------------------------------------------------------------------------------------
// Test iv

void StiffnessTestOptions::validate() const {
  check_payloads(payload_masses, "test iv");
  if (!(cc_radius > 0) || !std::isfinite(cc_radius))
    throw InvalidArgument(fmt::format("test iv: C-c radius must be positive and finite, got {} m", cc_radius));
  if (shapes.empty()) throw InvalidArgument("test iv: no shape given");
  if (holds.empty()) throw InvalidArgument("test iv: no hold mode given");
  solver.validate();
}

const StiffnessCurve* StiffnessPrediction::find(TestShape shape, statics::Hold hold) const {
  for (const auto& c : curves)
    if (c.shape == shape && c.hold == hold) return &c;
  return nullptr;
}

StiffnessPrediction predict_stiffness_test(const model::RobotModel& model, const StiffnessTestOptions& options) {
  options.validate();
  const auto directions = statics::uniform_directions(model, options.friction);
  StiffnessPrediction p;
  for (TestShape shape : options.shapes) {
    const auto configuration = shape == TestShape::Cc ? kinematics::cc_configuration(model, options.cc_radius)
                                                      : kinematics::straight_configuration(model);
    for (statics::Hold hold : options.holds) {
      const auto sweep =
          statics::stiffness_sweep(model, configuration, options.payload_masses, hold, directions, options.solver,
                                   options.tension_floor);
      const std::string curve_name = fmt::format("test iv, {} shape, {} hold", shape == TestShape::Cc ? "C-c" : "straight",
                                                 statics::to_string(hold));
      if (sweep.unloaded.status != statics::Status::Converged) {
        p.status = PredictionStatus::SolveFailed;
        p.message = fmt::format("{}, unloaded: {}", curve_name, sweep.unloaded.brief_report());
        return p;
      }
      StiffnessCurve curve;
      curve.shape = shape;
      curve.hold = hold;
      curve.unloaded_max_tension = sweep.unloaded.tensions.maxCoeff();
      const Vector3 p0 = sweep.unloaded.X_WT.translation();
      for (const auto& point : sweep.points) {
        // The sweep solved each loaded point again from other starts where the unloaded one
        // failed or (tension hold) found an unstable equilibrium (statics/stiffness.hpp).
        const statics::StaticsResult& r = point.result;
        if (r.status != statics::Status::Converged) {
          p.status = PredictionStatus::SolveFailed;
          p.message = fmt::format("{}, payload {}: {}", curve_name, grams(point.payload_mass), point.result.brief_report());
          return p;
        }
        StiffnessPoint out;
        out.payload_mass = point.payload_mass;
        const Vector3 d = r.X_WT.translation() - p0;
        out.deflection = d.norm();
        out.displacement = bending_plane_vector(model, d);
        out.across = model.X_WB().linear().col(0).dot(d);
        out.max_tension = r.tensions.maxCoeff();
        out.stable = r.stability_checked ? r.stable : true;
        out.start = point.start;
        out.slack_cables = r.slack_cables;
        out.floored_cables = point.floored;
        curve.points.push_back(std::move(out));
      }
      p.curves.push_back(std::move(curve));
    }
  }
  p.status = PredictionStatus::Predicted;
  return p;
}

std::vector<double> measured_payloads(const StiffnessMeasurement& measurement) {
  std::vector<double> v{0.0};
  for (const auto& s : measurement.samples) v.push_back(s.payload_mass);
  return distinct_sorted(v);
}

StiffnessComparison compare_stiffness_test(const StiffnessPrediction& prediction, const StiffnessMeasurement& m) {
  if (!prediction.is_predicted()) throw InvalidArgument("test iv: cannot compare with a failed prediction: " + prediction.message);
  if (m.samples.empty()) throw InvalidArgument(where(m.source, "no measured deflections"));
  StiffnessComparison c;
  std::map<std::pair<int, int>, int> seen;  // (shape, payload index) → row
  std::vector<double> all, straight, cc;
  for (const auto& s : m.samples) {
    const StiffnessCurve* curve = prediction.find(s.shape, statics::Hold::Displacement);
    const char* shape = s.shape == TestShape::Cc ? "C-c" : "straight";
    if (!curve)
      throw InvalidArgument(fmt::format("{}: the experiment has no displacement-hold {} curve",
                                        row_text(m.source, s.row), shape));
    std::vector<double> payloads;
    for (const auto& pt : curve->points) payloads.push_back(pt.payload_mass);
    const int i = find_payload(payloads, s.payload_mass);
    if (i < 0)
      throw InvalidArgument(fmt::format("{}: payload {} is not one of the experiment's payloads ({})",
                                        row_text(m.source, s.row), grams(s.payload_mass), grams_list(payloads)));
    const auto [it, inserted] = seen.emplace(std::make_pair(static_cast<int>(s.shape), i), s.row);
    if (!inserted)
      throw InvalidArgument(fmt::format("{}: repeats row {} ({} shape, payload {})", row_text(m.source, s.row),
                                        it->second, shape, grams(s.payload_mass)));
    const double predicted = curve->points[i].deflection;
    c.predicted.push_back(predicted);
    c.residuals.push_back(s.deflection - predicted);
    const double e = std::abs(s.deflection - predicted);
    all.push_back(e);
    (s.shape == TestShape::Cc ? cc : straight).push_back(e);
  }
  c.error = summarize_errors(all);
  c.straight_error = summarize_errors(straight);
  c.cc_error = summarize_errors(cc);
  return c;
}

// ---------------------------------------------------------------------------------------------
// Synthetic measurements

double standard_normal(std::mt19937_64& rng) {
  // Two uniforms in (0, 1) from the top 53 bits; Box–Muller's cosine branch.
  constexpr double k = 1.0 / 9007199254740992.0;  // 2^-53
  const double u1 = (static_cast<double>(rng() >> 11) + 0.5) * k;
  const double u2 = (static_cast<double>(rng() >> 11) + 0.5) * k;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * units::kPi * u2);
}

SectionMeasurement synthetic_section_measurement(const SectionPrediction& prediction, double noise,
                                                 std::mt19937_64& rng) {
  if (!prediction.is_predicted()) throw InvalidArgument("test ii: no synthetic data from a failed prediction: " + prediction.message);
  if (!(noise >= 0)) throw InvalidArgument(fmt::format("noise must be zero or positive, got {} m", noise));
  SectionMeasurement m;
  int row = 2;
  for (const auto& run : prediction.runs)
    for (const auto& step : run.steps)
      for (size_t d = 1; d < step.disks.size(); ++d) {
        SectionSample s;
        s.row = row++;
        s.step = step.step;
        s.payload_mass = run.payload_mass;
        s.disk = static_cast<int>(d);
        s.bend = step.bend;
        s.position = step.disks[d];
        s.position.x() += noise * standard_normal(rng);
        s.position.y() += noise * standard_normal(rng);
        m.samples.push_back(s);
      }
  return m;
}

CcMeasurement synthetic_cc_measurement(const CcPrediction& prediction, double position_noise, double heading_noise,
                                       std::mt19937_64& rng) {
  if (!prediction.is_predicted()) throw InvalidArgument("test iii: no synthetic data from a failed prediction: " + prediction.message);
  if (!(position_noise >= 0) || !(heading_noise >= 0))
    throw InvalidArgument(fmt::format("noise must be zero or positive, got {} m and {} rad", position_noise, heading_noise));
  CcMeasurement m;
  int row = 2;
  auto add = [&](const CcPose& pose, TestShape shape) {
    for (size_t f = 1; f < pose.frames.size(); ++f) {
      CcSample s;
      s.row = row++;
      s.shape = shape;
      s.frame = static_cast<int>(f);
      s.position = pose.frames[f].position;
      s.position.x() += position_noise * standard_normal(rng);
      s.position.y() += position_noise * standard_normal(rng);
      s.heading = pose.frames[f].heading + heading_noise * standard_normal(rng);
      m.samples.push_back(s);
    }
  };
  if (prediction.has_straight) add(prediction.straight, TestShape::Straight);
  add(prediction.cc, TestShape::Cc);
  return m;
}

StiffnessMeasurement synthetic_stiffness_measurement(const StiffnessPrediction& prediction, double noise,
                                                     std::mt19937_64& rng) {
  if (!prediction.is_predicted()) throw InvalidArgument("test iv: no synthetic data from a failed prediction: " + prediction.message);
  if (!(noise >= 0)) throw InvalidArgument(fmt::format("noise must be zero or positive, got {} m", noise));
  StiffnessMeasurement m;
  int row = 2;
  for (const auto& curve : prediction.curves) {
    if (curve.hold != statics::Hold::Displacement) continue;
    for (const auto& pt : curve.points) {
      if (pt.payload_mass <= kPayloadTolerance) continue;  // the unloaded reference: zero by definition
      StiffnessSample s;
      s.row = row++;
      s.shape = curve.shape;
      s.payload_mass = pt.payload_mass;
      s.deflection = std::abs(pt.deflection + noise * standard_normal(rng));
      m.samples.push_back(s);
    }
  }
  return m;
}

}  // namespace slender::calibration
