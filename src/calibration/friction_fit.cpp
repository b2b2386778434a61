#include "slender/calibration/friction_fit.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/core/units.hpp"

namespace slender::calibration {

namespace {

std::string where(const FrictionDataset& dataset, const std::string& what) {
  return dataset.source.empty() ? what : fmt::format("{}: {}", dataset.source, what);
}

std::string row_text(const FrictionDataset& dataset, int row) { return where(dataset, fmt::format("row {}", row)); }

std::string deg_text(double rad) { return fmt::format("{:g}°", units::rad_to_deg(rad)); }

/// "row 4", "rows 3–17" for a run, else "rows 3, 5, 9" (at most eight listed).
std::string rows_text(std::vector<int> rows) {
  std::sort(rows.begin(), rows.end());
  if (rows.size() == 1) return fmt::format("row {}", rows.front());
  bool contiguous = true;
  for (size_t i = 1; i < rows.size(); ++i) contiguous = contiguous && rows[i] == rows[i - 1] + 1;
  if (contiguous) return fmt::format("rows {}–{}", rows.front(), rows.back());
  std::string text = "rows ";
  for (size_t i = 0; i < rows.size() && i < 8; ++i) text += (i ? ", " : "") + std::to_string(rows[i]);
  if (rows.size() > 8) text += ", …";
  return text;
}

void check_sample(const FrictionDataset& dataset, const FrictionSample& s) {
  auto fail = [&](const std::string& what) { throw InvalidArgument(fmt::format("{}: {}", row_text(dataset, s.row), what)); };
  if (!std::isfinite(s.cable_angle)) fail(fmt::format("cable angle is not a finite number ({})", s.cable_angle));
  if (!std::isfinite(s.weight_force)) fail(fmt::format("weight force is not a finite number ({})", s.weight_force));
  if (!std::isfinite(s.load_cell_force))
    fail(fmt::format("load-cell force is not a finite number ({})", s.load_cell_force));
  if (s.cable_angle <= 0.0 || s.cable_angle >= units::kPi)
    fail(fmt::format("cable angle must be in (0°, 180°), got {} ({:g} rad)", deg_text(s.cable_angle), s.cable_angle));
  if (s.weight_force <= 0.0) fail(fmt::format("weight force must be positive, got {:g} N", s.weight_force));
  if (s.load_cell_force <= 0.0) fail(fmt::format("load-cell force must be positive, got {:g} N", s.load_cell_force));
}

/// Indices of the samples grouped by cable angle (groups by increasing angle, members in dataset order).
std::vector<std::vector<size_t>> group_by_angle(const std::vector<FrictionSample>& samples, double tolerance) {
  std::vector<size_t> order(samples.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return samples[a].cable_angle < samples[b].cable_angle; });
  std::vector<std::vector<size_t>> groups;
  double first_angle = 0.0;
  for (size_t i : order) {
    if (groups.empty() || samples[i].cable_angle - first_angle > tolerance) {
      groups.emplace_back();
      first_angle = samples[i].cable_angle;
    }
    groups.back().push_back(i);
  }
  for (auto& g : groups) std::sort(g.begin(), g.end());
  return groups;
}

AngleFit fit_angle(const FrictionDataset& dataset, const std::vector<size_t>& members) {
  const auto& samples = dataset.samples;
  AngleFit fit;
  fit.sample_count = static_cast<int>(members.size());
  double angle_sum = 0.0;
  for (size_t i : members) {
    fit.rows.push_back(samples[i].row);
    fit.normal_forces.push_back(normal_force(samples[i]));
    fit.friction_forces.push_back(friction_force(samples[i]));
    angle_sum += samples[i].cable_angle;
  }
  fit.cable_angle = angle_sum / static_cast<double>(members.size());

  const std::string group = where(dataset, fmt::format("cable angle {} ({})", deg_text(fit.cable_angle), rows_text(fit.rows)));
  if (members.size() < 2)
    throw InvalidArgument(fmt::format("{}: a single sample; the line F_f = μ·F_N needs at least two weights there",
                                      group));
  const double w0 = samples[members.front()].weight_force;
  const bool one_weight = std::all_of(members.begin(), members.end(), [&](size_t i) {
    return std::abs(samples[i].weight_force - w0) <= 1e-9 * std::abs(w0);
  });
  if (one_weight)
    throw InvalidArgument(fmt::format("{}: a single weight ({:g} N) in every sample; the line F_f = μ·F_N needs at "
                                      "least two weights there",
                                      group, w0));

  // Least-squares line through the origin: one column F_N, right-hand side F_f.
  const Eigen::Index n = static_cast<Eigen::Index>(members.size());
  const Eigen::Map<const Eigen::VectorXd> f_n(fit.normal_forces.data(), n);
  const Eigen::Map<const Eigen::VectorXd> f_f(fit.friction_forces.data(), n);
  const Eigen::MatrixXd A = f_n;
  fit.mu = A.colPivHouseholderQr().solve(f_f)(0);
  const Eigen::VectorXd r = f_f - fit.mu * f_n;
  fit.residuals.assign(r.data(), r.data() + n);

  const double ss_res = r.squaredNorm();
  const double s2 = ss_res / static_cast<double>(n - 1);
  fit.mu_standard_error = std::sqrt(s2 / f_n.squaredNorm());
  const double ss_tot = (f_f.array() - f_f.mean()).square().sum();
  fit.r_squared = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : (ss_res > 0.0 ? 0.0 : 1.0);
  return fit;
}

}  // namespace

double friction_force(const FrictionSample& sample) { return sample.load_cell_force - sample.weight_force; }

double normal_force(const FrictionSample& sample) {
  return (sample.load_cell_force + sample.weight_force) * std::sin(0.5 * sample.cable_angle);
}

void FitOptions::validate() const {
  if (!std::isfinite(angle_tolerance) || angle_tolerance < 0.0)
    throw InvalidArgument(fmt::format("FitOptions: angle_tolerance must be finite and ≥ 0, got {:g}", angle_tolerance));
  if (!std::isfinite(standard_error_floor) || standard_error_floor <= 0.0)
    throw InvalidArgument(
        fmt::format("FitOptions: standard_error_floor must be finite and > 0, got {:g}", standard_error_floor));
}

std::array<double, 3> FrictionFit::standard_errors() const {
  return {std::sqrt(covariance(0, 0)), std::sqrt(covariance(1, 1)), std::sqrt(covariance(2, 2))};
}

double FrictionFit::mu_standard_error(double psi) const {
  const Eigen::Vector3d x(1.0, psi, psi * psi);
  return std::sqrt(std::max(0.0, x.dot(covariance * x)));
}

namespace {
Eigen::Vector3d per_degree_scale() {
  const double k = 1.0 / units::kDegPerRad;
  return {1.0, k, k * k};
}
}  // namespace

std::array<double, 3> FrictionFit::coefficients_per_degree() const {
  const Eigen::Vector3d s = per_degree_scale();
  const auto& c = friction.coefficients;
  return {c[0] * s[0], c[1] * s[1], c[2] * s[2]};
}

Eigen::Matrix3d FrictionFit::covariance_per_degree() const {
  const Eigen::DiagonalMatrix<double, 3> D(per_degree_scale());
  return D * covariance * D;
}

std::array<double, 3> FrictionFit::standard_errors_per_degree() const {
  const Eigen::Matrix3d C = covariance_per_degree();
  return {std::sqrt(C(0, 0)), std::sqrt(C(1, 1)), std::sqrt(C(2, 2))};
}

FrictionFit fit_friction(const FrictionDataset& dataset, const FitOptions& options) {
  options.validate();
  for (const auto& s : dataset.samples) check_sample(dataset, s);

  FrictionFit fit;
  fit.sample_count = static_cast<int>(dataset.samples.size());
  const auto groups = group_by_angle(dataset.samples, options.angle_tolerance);
  if (groups.size() < 3) {
    std::string found;
    for (const auto& g : groups) {
      std::vector<int> rows;
      for (size_t i : g) rows.push_back(dataset.samples[i].row);
      found += fmt::format("{}{} ({})", found.empty() ? "" : ", ", deg_text(dataset.samples[g.front()].cable_angle),
                           rows_text(rows));
    }
    throw InvalidArgument(where(dataset, fmt::format("{} distinct cable angle{}{}{}; the quadratic μ(ψ) needs at least three",
                                                     groups.size(), groups.size() == 1 ? "" : "s",
                                                     found.empty() ? "" : ": ", found)));
  }
  for (const auto& g : groups) fit.angles.push_back(fit_angle(dataset, g));

  // Weighted quadratic through the per-angle μ: rows scaled by √w, w = 1/se² (normalised to max 1).
  const Eigen::Index m = static_cast<Eigen::Index>(fit.angles.size());
  Eigen::MatrixXd X(m, 3);
  Eigen::VectorXd mu(m), w(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const auto& a = fit.angles[static_cast<size_t>(i)];
    X.row(i) << 1.0, a.cable_angle, a.cable_angle * a.cable_angle;
    mu(i) = a.mu;
    const double se = std::max(a.mu_standard_error, options.standard_error_floor);
    w(i) = 1.0 / (se * se);
  }
  const double w_max = w.maxCoeff();
  const Eigen::VectorXd sqrt_w = (w / w_max).cwiseSqrt();
  const Eigen::MatrixXd Xw = sqrt_w.asDiagonal() * X;
  const Eigen::Vector3d c = Xw.colPivHouseholderQr().solve(sqrt_w.cwiseProduct(mu));
  fit.friction.coefficients = {c(0), c(1), c(2)};

  const Eigen::VectorXd r = mu - X * c;
  fit.quadratic_residuals.assign(r.data(), r.data() + m);
  fit.chi_square = (w.array() * r.array().square()).sum();
  fit.degrees_of_freedom = static_cast<int>(m) - 3;
  fit.is_exact_fit = fit.degrees_of_freedom == 0;
  if (!fit.is_exact_fit) {
    // (Xᵀ W X)⁻¹ from the per-angle errors (Xw holds the weights normalised by w_max), inflated by
    // the reduced χ² when the quadratic fits worse than those errors allow; never shrunk.
    const double reduced_chi_square = fit.chi_square / fit.degrees_of_freedom;
    fit.covariance = std::max(1.0, reduced_chi_square) / w_max * (Xw.transpose() * Xw).inverse();
  }
  return fit;
}

}  // namespace slender::calibration
