#include "slender/calibration/parameter_fit.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/model/mounting.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::calibration {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::string known_names() {
  std::string s;
  for (FitParameter p : all_fit_parameters()) s += (s.empty() ? "" : ", ") + std::string(parameter_name(p));
  return s;
}

/// One evaluation of r at ln-scales x of the free parameters (the others at 0).
struct Evaluator {
  const model::RobotDescription& robot;
  const std::vector<FitParameter>& parameters;
  const FitMeasurements& data;
  int evaluations = 0;

  Residuals operator()(const VectorX& x) {
    std::vector<double> scales(parameters.size());
    for (size_t i = 0; i < parameters.size(); ++i) scales[i] = std::exp(x[static_cast<Eigen::Index>(i)]);
    ++evaluations;
    const model::RobotDescription scaled = scale_robot(robot, parameters, scales);
    // A land the step would make wider than its disk is no robot: a failed trial, which the
    // Levenberg–Marquardt steps answer with more damping (a shorter step), not a bad input.
    for (size_t s = 0; s < scaled.sections.size(); ++s)
      if (scaled.sections[s].joint_land > scaled.sections[s].disk.outer_diameter) {
        Residuals wide;
        wide.message = fmt::format("the land of section {} would be {:.4g} mm, wider than its disk", s + 1,
                                   scaled.sections[s].joint_land * 1e3);
        return wide;
      }
    return measurement_residuals(scaled, data);
  }
};

/// A step of ln(scale) below this changes nothing that matters.
constexpr double kNegligibleStep = 1e-9;

double rms(const VectorX& r) { return r.size() ? std::sqrt(r.squaredNorm() / static_cast<double>(r.size())) : 0.0; }

/// ∂r/∂x_j by central differences over the free coordinates; false and a message when a column fails.
bool jacobian(Evaluator& evaluate, const VectorX& x, const VectorX& r, const std::vector<int>& free, double h,
              MatrixX& J, std::string& message) {
  J.resize(r.size(), static_cast<Eigen::Index>(free.size()));
  for (size_t c = 0; c < free.size(); ++c) {
    VectorX xp = x, xm = x;
    xp[free[c]] += h;
    xm[free[c]] -= h;
    const Residuals rp = evaluate(xp), rm = evaluate(xm);
    const auto col = static_cast<Eigen::Index>(c);
    if (rp.is_predicted() && rm.is_predicted()) J.col(col) = (rp.values - rm.values) / (2.0 * h);
    else if (rp.is_predicted()) J.col(col) = (rp.values - r) / h;
    else if (rm.is_predicted()) J.col(col) = (r - rm.values) / h;
    else {
      message = fmt::format("the model does not solve near the current parameters: {}", rp.message);
      return false;
    }
  }
  return true;
}

struct LmOutcome {
  FitStatus status = FitStatus::SolveFailed;
  std::string message;
  VectorX x, r;
  MatrixX J;  ///< at x
  int iterations = 0;
};

/// Levenberg–Marquardt over the free coordinates of x, from x0 (whose residuals are r0).
LmOutcome levenberg_marquardt(Evaluator& evaluate, const VectorX& x0, const VectorX& r0, const std::vector<int>& free,
                              const ParameterFitOptions& options, int& iteration_counter) {
  LmOutcome out;
  out.x = x0;
  out.r = r0;
  if (!jacobian(evaluate, out.x, out.r, free, options.difference_step, out.J, out.message)) return out;
  double lambda = options.initial_damping;
  double cost = out.r.squaredNorm();
  for (int it = 0; it < options.max_iterations; ++it) {
    if (cost <= 1e-30 * static_cast<double>(std::max<Eigen::Index>(1, out.r.size()))) break;  // exact
    const MatrixX A = out.J.transpose() * out.J;
    const VectorX g = out.J.transpose() * out.r;
    bool accepted = false;
    double new_cost = cost;
    VectorX step;
    bool negligible = false;
    for (int attempt = 0; attempt < 8 && !accepted; ++attempt) {
      MatrixX M = A;
      for (Eigen::Index i = 0; i < M.rows(); ++i) M(i, i) += lambda * std::max(A(i, i), 1e-30);
      step = M.ldlt().solve(-g);
      if (!step.allFinite()) {
        lambda *= 10.0;
        continue;
      }
      const double longest = step.cwiseAbs().maxCoeff();
      if (longest < kNegligibleStep) {  // the scales would change by less than 1e-9 relative: done
        negligible = true;
        break;
      }
      if (longest > 1.0) step *= 1.0 / longest;  // at most a factor e per step
      VectorX x_new = out.x;
      for (size_t c = 0; c < free.size(); ++c) x_new[free[c]] += step[static_cast<Eigen::Index>(c)];
      const Residuals trial = evaluate(x_new);
      if (trial.is_predicted() && trial.values.squaredNorm() < cost) {
        accepted = true;
        new_cost = trial.values.squaredNorm();
        out.x = x_new;
        out.r = trial.values;
        lambda = std::max(lambda / 10.0, 1e-12);
      } else {
        lambda *= 10.0;
      }
    }
    if (!accepted || negligible) break;  // no step lowers the cost: at the minimum (to the model's precision)
    ++out.iterations;
    ++iteration_counter;
    if (options.progress) options.progress(iteration_counter, rms(out.r));
    const bool small_gain = cost - new_cost <= options.tolerance * cost;
    cost = new_cost;
    if (!jacobian(evaluate, out.x, out.r, free, options.difference_step, out.J, out.message)) return out;
    if (small_gain || step.cwiseAbs().maxCoeff() < kNegligibleStep) break;
  }
  out.status = FitStatus::Fitted;
  return out;
}

}  // namespace

double land_reference(const model::SectionDescription& section) {
  if (section.joint_kind == model::JointKind::Continuous) return 0.0;
  return section.joint_land > 0.0 ? section.joint_land : kLandReference;
}

const char* parameter_name(FitParameter parameter) {
  switch (parameter) {
    case FitParameter::CableStiffness: return "cable_EA";
    case FitParameter::Friction: return "mu";
    case FitParameter::BackboneModulus: return "E_backbone";
    case FitParameter::DiskMass: return "disk_mass";
    case FitParameter::Land: return "land";
  }
  return "?";
}

const char* parameter_meaning(FitParameter parameter) {
  switch (parameter) {
    case FitParameter::CableStiffness: return "scale on every cable's axial stiffness EA";
    case FitParameter::Friction: return "scale on the friction law mu(psi)";
    case FitParameter::BackboneModulus: return "scale on every section's backbone modulus E";
    case FitParameter::DiskMass: return "scale on every section's disk mass";
    case FitParameter::Land:
      return "scale on the pivot land's width of every bevelled and twin-pivot section (on 1 mm where it has none)";
  }
  return "?";
}

const std::vector<FitParameter>& all_fit_parameters() {
  static const std::vector<FitParameter> all{FitParameter::CableStiffness, FitParameter::Friction,
                                             FitParameter::BackboneModulus, FitParameter::DiskMass, FitParameter::Land};
  return all;
}

std::vector<FitParameter> parse_fit_parameters(const std::string& list) {
  std::vector<FitParameter> out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const std::string name = trim(item);
    if (name.empty()) throw InvalidArgument(fmt::format("--params: empty name in '{}'; known: {}", list, known_names()));
    const auto& all = all_fit_parameters();
    const auto it = std::find_if(all.begin(), all.end(), [&](FitParameter p) { return name == parameter_name(p); });
    if (it == all.end()) throw InvalidArgument(fmt::format("--params: unknown parameter '{}'; known: {}", name, known_names()));
    if (std::find(out.begin(), out.end(), *it) != out.end())
      throw InvalidArgument(fmt::format("--params: '{}' is given twice", name));
    out.push_back(*it);
  }
  if (out.empty()) throw InvalidArgument(fmt::format("--params: no parameter given; known: {}", known_names()));
  return out;
}

model::RobotDescription scale_robot(const model::RobotDescription& robot, const std::vector<FitParameter>& parameters,
                                    const std::vector<double>& scales) {
  if (parameters.size() != scales.size())
    throw InvalidArgument(fmt::format("{} parameters but {} scales", parameters.size(), scales.size()));
  model::RobotDescription d = robot;
  for (size_t i = 0; i < parameters.size(); ++i) {
    const double s = scales[i];
    if (!(s > 0) || !std::isfinite(s))
      throw InvalidArgument(fmt::format("scale of {} must be positive and finite, got {}", parameter_name(parameters[i]), s));
    switch (parameters[i]) {
      case FitParameter::CableStiffness:
        for (auto& c : d.cables) c.axial_stiffness *= s;
        break;
      case FitParameter::Friction:
        for (double& c : d.friction.coefficients) c *= s;
        break;
      case FitParameter::BackboneModulus:
        for (auto& sec : d.sections) sec.backbone.youngs_modulus *= s;
        break;
      case FitParameter::DiskMass:
        for (auto& sec : d.sections) sec.disk.mass *= s;
        break;
      case FitParameter::Land:
        for (auto& sec : d.sections) sec.joint_land = land_reference(sec) * s;
        break;
    }
  }
  return d;
}

int FitMeasurements::residual_count() const {
  int n = 0;
  for (const auto& m : section) n += 2 * static_cast<int>(m.samples.size());
  for (const auto& m : cc) n += 2 * static_cast<int>(m.samples.size());
  for (const auto& m : stiffness) n += static_cast<int>(m.samples.size());
  return n;
}

Residuals measurement_residuals(const model::RobotDescription& robot, const FitMeasurements& data) {
  Residuals out;
  std::vector<double> r;
  r.reserve(static_cast<size_t>(data.residual_count()));
  auto push2 = [&](const std::vector<PlanarPoint>& v) {
    for (const auto& p : v) {
      r.push_back(p.x());
      r.push_back(p.y());
    }
  };
  auto fail = [&](const std::string& source, const std::string& message) {
    out.message = source.empty() ? message : fmt::format("{}: {}", source, message);
    return out;
  };

  for (const auto& m : data.section) {
    SectionTestOptions o = data.section_options;
    o.steps = measured_steps(m);
    if (o.steps < 1)
      throw InvalidArgument(fmt::format("{}: test ii needs at least steps 0 and 1", m.source.empty() ? "<input>" : m.source));
    o.payload_masses = measured_payloads(m);
    const auto model = model::RobotModel::compile(section_test_robot(robot, o, data.base));
    const auto p = predict_section_test(model, o);
    if (!p.is_predicted()) return fail(m.source, p.message);
    push2(compare_section_test(p, m).residuals);
  }

  if (!data.cc.empty() || !data.stiffness.empty()) {
    model::RobotDescription mounted = robot;
    mounted.base = data.base;
    const auto model = model::RobotModel::compile(mounted);
    for (const auto& m : data.cc) {
      CcTestOptions o = data.cc_options;
      o.straight = std::any_of(m.samples.begin(), m.samples.end(),
                               [](const CcSample& s) { return s.shape == TestShape::Straight; });
      const auto p = predict_cc_test(model, o);
      if (!p.is_predicted()) return fail(m.source, p.message);
      push2(compare_cc_test(p, m).residuals);
    }
    for (const auto& m : data.stiffness) {
      StiffnessTestOptions o = data.stiffness_options;
      o.payload_masses = measured_payloads(m);
      o.holds = {statics::Hold::Displacement};
      o.shapes.clear();
      for (TestShape shape : {TestShape::Straight, TestShape::Cc})
        if (std::any_of(m.samples.begin(), m.samples.end(), [&](const StiffnessSample& s) { return s.shape == shape; }))
          o.shapes.push_back(shape);
      if (o.shapes.empty()) throw InvalidArgument(fmt::format("{}: no measured deflections", m.source));
      const auto p = predict_stiffness_test(model, o);
      if (!p.is_predicted()) return fail(m.source, p.message);
      for (double e : compare_stiffness_test(p, m).residuals) r.push_back(e);
    }
  }
  out.values = Eigen::Map<const VectorX>(r.data(), static_cast<Eigen::Index>(r.size()));
  out.status = PredictionStatus::Predicted;
  return out;
}

void ParameterFitOptions::validate() const {
  if (max_iterations < 1) throw InvalidArgument(fmt::format("fit: iteration limit must be at least 1, got {}", max_iterations));
  if (!(difference_step > 0) || difference_step > 0.1)
    throw InvalidArgument(fmt::format("fit: difference step must be in (0, 0.1], got {}", difference_step));
  if (!(tolerance > 0)) throw InvalidArgument(fmt::format("fit: tolerance must be positive, got {}", tolerance));
  if (!(initial_damping > 0)) throw InvalidArgument(fmt::format("fit: damping must be positive, got {}", initial_damping));
}

ParameterFit fit_parameters(const model::RobotDescription& robot, const std::vector<FitParameter>& parameters,
                            const FitMeasurements& data, const ParameterFitOptions& options) {
  options.validate();
  if (parameters.empty()) throw InvalidArgument("fit: no parameter to fit");
  for (size_t i = 0; i < parameters.size(); ++i)
    for (size_t k = 0; k < i; ++k)
      if (parameters[i] == parameters[k])
        throw InvalidArgument(fmt::format("fit: parameter {} is given twice", parameter_name(parameters[i])));
  const int m = data.residual_count();
  if (m == 0) throw InvalidArgument("fit: no measurements");
  if (m <= static_cast<int>(parameters.size()))
    throw InvalidArgument(fmt::format("fit: {} residuals cannot determine {} parameters", m, parameters.size()));

  ParameterFit fit;
  fit.residual_count = m;
  for (FitParameter p : parameters) {
    FittedParameter f;
    f.parameter = p;
    f.name = parameter_name(p);
    fit.parameters.push_back(f);
  }
  fit.fitted = robot;

  Evaluator evaluate{robot, parameters, data};
  const auto n = static_cast<Eigen::Index>(parameters.size());
  VectorX x = VectorX::Zero(n);
  const Residuals start = evaluate(x);
  if (!start.is_predicted()) {
    fit.message = "at the start: " + start.message;
    fit.evaluations = evaluate.evaluations;
    return fit;
  }
  fit.residuals_before = start.values;
  fit.rms_before = rms(start.values);

  std::vector<int> free;
  for (int i = 0; i < static_cast<int>(n); ++i) free.push_back(i);
  VectorX r = start.values;
  MatrixX covariance;
  while (true) {
    if (free.empty()) {
      r = start.values;
      x.setZero();
      break;
    }
    const LmOutcome lm = levenberg_marquardt(evaluate, x, r, free, options, fit.iterations);
    if (lm.status != FitStatus::Fitted) {
      fit.message = lm.message;
      fit.evaluations = evaluate.evaluations;
      return fit;
    }
    x = lm.x;
    r = lm.r;
    // Covariance of the free x: σ²·(JᵀJ)⁻¹, by eigen-decomposition of the column-normalised JᵀJ
    // so that a direction the data cannot see shows as an infinite variance.
    const auto p = static_cast<Eigen::Index>(free.size());
    const double sigma2 = r.squaredNorm() / static_cast<double>(m - p);
    const MatrixX A = lm.J.transpose() * lm.J;
    VectorX d = A.diagonal().cwiseSqrt();
    for (Eigen::Index i = 0; i < p; ++i)
      if (!(d[i] > 0)) d[i] = 1.0;  // a column of zeros: an invisible direction of its own
    const MatrixX N = d.cwiseInverse().asDiagonal() * A * d.cwiseInverse().asDiagonal();
    const Eigen::SelfAdjointEigenSolver<MatrixX> eig(N);
    const double threshold = 1e-12 * std::max(eig.eigenvalues().maxCoeff(), 1e-300);
    MatrixX Ninv = MatrixX::Zero(p, p);
    for (Eigen::Index k = 0; k < p; ++k)
      if (eig.eigenvalues()[k] > threshold)
        Ninv += eig.eigenvectors().col(k) * eig.eigenvectors().col(k).transpose() / eig.eigenvalues()[k];
    covariance = sigma2 * d.cwiseInverse().asDiagonal() * Ninv * d.cwiseInverse().asDiagonal();
    VectorX variance = covariance.diagonal();
    for (Eigen::Index k = 0; k < p; ++k)
      if (eig.eigenvalues()[k] <= threshold)
        for (Eigen::Index i = 0; i < p; ++i)
          if (std::abs(eig.eigenvectors()(i, k)) > 1e-3) variance[i] = std::numeric_limits<double>::infinity();
    // The worst parameter with se(x) ≥ 1 (se(s) ≥ s) is held at its start and the rest refitted.
    int worst = -1;
    double worst_se = 1.0;
    for (Eigen::Index i = 0; i < p; ++i) {
      const double se = std::sqrt(std::max(variance[i], 0.0));
      if (!(se < worst_se)) {
        worst_se = se;
        worst = static_cast<int>(i);
      }
    }
    if (worst < 0) {
      for (Eigen::Index i = 0; i < p; ++i) {
        FittedParameter& f = fit.parameters[free[i]];
        f.scale = std::exp(x[free[i]]);
        f.standard_error = f.scale * std::sqrt(variance[i]);
        f.identifiable = true;
      }
      break;
    }
    FittedParameter& f = fit.parameters[free[worst]];
    f.unidentified_scale = std::exp(x[free[worst]]);
    f.standard_error = std::isfinite(worst_se) ? f.unidentified_scale * worst_se : std::numeric_limits<double>::infinity();
    f.scale = 1.0;
    f.identifiable = false;
    x[free[worst]] = 0.0;
    free.erase(free.begin() + worst);
    const Residuals again = evaluate(x);
    if (!again.is_predicted()) {
      fit.message = "after holding " + f.name + " at its start: " + again.message;
      fit.evaluations = evaluate.evaluations;
      return fit;
    }
    r = again.values;
  }

  fit.covariance = free.empty() ? MatrixX() : covariance;
  if (!free.empty()) {
    // Scale the covariance of x to that of the scales: cov(s) = diag(s)·cov(x)·diag(s).
    VectorX s(static_cast<Eigen::Index>(free.size()));
    for (size_t i = 0; i < free.size(); ++i) s[static_cast<Eigen::Index>(i)] = std::exp(x[free[i]]);
    fit.covariance = s.asDiagonal() * covariance * s.asDiagonal();
  }
  fit.residuals_after = r;
  fit.rms_after = rms(r);
  fit.sigma = std::sqrt(r.squaredNorm() / static_cast<double>(m - static_cast<int>(free.size())));
  std::vector<FitParameter> applied;
  std::vector<double> scales;
  for (const auto& f : fit.parameters)
    if (f.identifiable) {
      applied.push_back(f.parameter);
      scales.push_back(f.scale);
    }
  fit.fitted = scale_robot(robot, applied, scales);
  fit.evaluations = evaluate.evaluations;
  fit.status = FitStatus::Fitted;
  return fit;
}

}  // namespace slender::calibration
