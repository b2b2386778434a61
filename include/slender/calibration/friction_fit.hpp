#pragma once
/// Friction calibration (paper Sec. IV.A, test i; model-notes §3 and §5).
///
/// The set-up: a cable passes through a hole in a fixed body disk and turns there by the
/// cable angle θ; the hole's axis bisects the turn. A standard weight W hangs on one end; a
/// motor with a load cell pulls the other end and reads F when the cable slips. With both
/// pieces leaning θ/2 from the hole's axis (model-notes §3, eq. 13 and 15):
///
///   friction  F_f = F − W,        normal  F_N = (F + W)·sin(θ/2),        F_f = μ(θ)·F_N.
///
/// fit_friction() does what the paper does, in two steps:
///  1. per cable angle, the least-squares line through the origin F_f = μ·F_N over every
///     sample at that angle: μ = Σ F_N·F_f / Σ F_N², its standard error from the residual
///     scatter, s/√(Σ F_N²) with s² = Σ r² / (n − 1), and R² (centred: 1 − Σr²/Σ(F_f − mean)²,
///     which may be negative when a line through the origin fits worse than a constant);
///  2. the weighted (wᵢ = 1/seᵢ²) least-squares quadratic μ(ψ) = c0 + c1·ψ + c2·ψ² through
///     the m per-angle μ, ψ = θ in rad. Its covariance is (Xᵀ W X)⁻¹ — the per-angle errors
///     propagated — times max(1, χ²/(m − 3)), χ² = Σ wᵢ rᵢ²: inflated when the quadratic fits
///     worse than those errors allow (the Birge ratio), never shrunk, since with one or two
///     degrees of freedom a small χ² is mostly chance. Testing the quadratic needs at least
///     four angles; with exactly three it passes through them, and the result says so
///     (is_exact_fit) and gives no uncertainty.
///
/// The fitted μ(ψ) is the friction law of the statics (model-notes §3), ψ the cable's turn at
/// a hole: FrictionFit::friction drops into a RobotDescription.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "slender/model/robot_description.hpp"

namespace slender::calibration {

/// One reading of the test-i rig [SI].
struct FrictionSample {
  double cable_angle = 0.0;      ///< θ, the cable's turn at the hole [rad], in (0, π)
  double weight_force = 0.0;     ///< W, the hanging weight's force on the cable [N], > 0
  double load_cell_force = 0.0;  ///< F, the load cell's reading at slip [N], > 0
  int row = 0;                   ///< where it came from (a CSV's line number), named in error messages
};

/// F_f = F − W [N]. Negative when noise exceeds the friction (small angles).
double friction_force(const FrictionSample& sample);
/// F_N = (F + W)·sin(θ/2) [N].
double normal_force(const FrictionSample& sample);

struct FrictionDataset {
  std::vector<FrictionSample> samples;
  /// Where the samples come from (a file name), named in error messages; may be empty.
  std::string source;
};

struct FitOptions {
  /// Samples whose cable angles differ by at most this much belong to one angle [rad], ≥ 0.
  double angle_tolerance = 1e-6;
  /// Least per-angle standard error used for the quadratic's weights (dimensionless, > 0).
  /// Exact data give se = 0 (or rounding noise); the floor makes their weights equal
  /// instead of infinite.
  double standard_error_floor = 1e-9;
  /// @throws InvalidArgument when an option is out of range.
  void validate() const;
};

/// The line F_f = μ·F_N through the origin at one cable angle.
struct AngleFit {
  double cable_angle = 0.0;  ///< mean θ of the group [rad]
  int sample_count = 0;
  double mu = 0.0;
  double mu_standard_error = 0.0;
  double r_squared = 0.0;  ///< centred R² (see the header comment)
  std::vector<int> rows;                 ///< samples' rows, in dataset order
  std::vector<double> normal_forces;     ///< F_N per sample [N]
  std::vector<double> friction_forces;   ///< F_f per sample [N]
  std::vector<double> residuals;         ///< F_f − μ·F_N per sample [N]
};

/// Result of fit_friction(). Coefficients are for ψ in rad; *_per_degree() give them for ψ in °.
struct FrictionFit {
  std::vector<AngleFit> angles;         ///< by increasing cable angle
  model::FrictionDescription friction;  ///< μ(ψ) = c0 + c1·ψ + c2·ψ², ψ [rad]
  /// Covariance of (c0, c1, c2), ψ in rad (see the header comment). Zero when !has_uncertainty().
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  /// Exactly three angles: the quadratic interpolates them; no uncertainty is available.
  bool is_exact_fit = false;
  double chi_square = 0.0;      ///< Σ wᵢ·(μᵢ − μ(ψᵢ))², wᵢ = 1/seᵢ² (with the floor)
  int degrees_of_freedom = 0;   ///< angles − 3
  std::vector<double> quadratic_residuals;  ///< μᵢ − μ(ψᵢ) per angle
  int sample_count = 0;

  bool has_uncertainty() const { return !is_exact_fit; }
  const std::array<double, 3>& coefficients() const { return friction.coefficients; }
  /// √diag(covariance); zeros when !has_uncertainty().
  std::array<double, 3> standard_errors() const;
  double mu(double psi) const { return friction.mu(psi); }
  /// Standard error of the fitted curve μ(ψ) at ψ [rad]: √(xᵀ C x), x = (1, ψ, ψ²).
  double mu_standard_error(double psi) const;
  /// The same law for ψ in degrees: (c0, c1·π/180, c2·(π/180)²), and its covariance.
  std::array<double, 3> coefficients_per_degree() const;
  std::array<double, 3> standard_errors_per_degree() const;
  Eigen::Matrix3d covariance_per_degree() const;
};

/// Fits μ per angle and the quadratic μ(ψ) (see the header comment).
/// @throws InvalidArgument, naming the row (and dataset.source), for a non-finite value, an
///   angle outside (0, π), a weight or load-cell force ≤ 0, an angle with one sample or one
///   weight only, or fewer than three distinct angles; and for bad options.
FrictionFit fit_friction(const FrictionDataset& dataset, const FitOptions& options = {});

}  // namespace slender::calibration
