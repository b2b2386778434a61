#include "slender/statics/statics_types.hpp"

#include <cmath>

#include <fmt/format.h>

#include "slender/core/error.hpp"

namespace slender::statics {

void Options::validate() const {
  if (!(residual_tolerance > 0)) throw InvalidArgument(fmt::format("residual tolerance must be positive, got {}", residual_tolerance));
  if (!(constraint_tolerance > 0))
    throw InvalidArgument(fmt::format("constraint tolerance must be positive, got {}", constraint_tolerance));
  if (max_iterations < 1) throw InvalidArgument(fmt::format("iteration limit must be at least 1, got {}", max_iterations));
  if (!(max_step > 0)) throw InvalidArgument(fmt::format("maximum step must be positive, got {}", max_step));
}

Vector3 Channel::force_on(const Vector3& p_W, Matrix3* df_dp) const {
  if (df_dp) df_dp->setZero();
  const Vector3 w = p_W - entry_W;
  const double t = w.dot(direction_W);
  if (t < 0.0 || t >= length + mouth_taper) return Vector3::Zero();
  const Vector3 r = w - t * direction_W;
  const double rho = r.norm();
  if (rho <= free_radius || rho == 0.0) return Vector3::Zero();
  const Vector3 n = r / rho;
  const double delta = rho - free_radius, x2 = delta * delta / (saturation * saturation);
  const double e = std::exp(-0.5 * x2);
  const double depth = delta * e, ddepth = (1.0 - x2) * e;  // h and h'
  // Past the mouth a smoothstep fade: s = 1 − 3u² + 2u³, u = (t − length)/taper.
  double fade = 1.0, dfade_dt = 0.0;
  if (t > length) {
    const double u = (t - length) / mouth_taper;
    fade = 1.0 - u * u * (3.0 - 2.0 * u);
    dfade_dt = -6.0 * u * (1.0 - u) / mouth_taper;
  }
  const Vector3 f = -stiffness * depth * n;
  if (df_dp) {
    // f = −k·h·n·s: ∂f/∂p = −k·s·(h'·n·nᵀ + h/ρ·(I − a·aᵀ − n·nᵀ)) − k·h·s'·n·aᵀ.
    const Matrix3 nn = n * n.transpose();
    *df_dp = -stiffness * fade *
                 (ddepth * nn + depth / rho * (Matrix3::Identity() - direction_W * direction_W.transpose() - nn)) +
             dfade_dt * f * direction_W.transpose();
  }
  return fade * f;
}

const char* to_string(Status status) {
  switch (status) {
    case Status::Converged: return "converged";
    case Status::MaxIterations: return "not converged (iteration limit)";
    case Status::Singular: return "not converged (singular system)";
    case Status::Infeasible: return "infeasible";
    case Status::RatedLoadExceeded: return "converged, rated load exceeded";
  }
  return "?";
}

std::string StaticsResult::brief_report() const {
  std::string s = fmt::format("{} after {} iterations, residual {:.2e} N·m", to_string(status), iterations, residual);
  if (stability_checked) {
    s += fmt::format(", {} under {} control", stable ? "stable" : "UNSTABLE", control_mode);
    if (min_stiffness_eigenvalue != 0.0) s += fmt::format(" (least stiffness eigenvalue {:.4g} N·m/rad)", min_stiffness_eigenvalue);
  }
  if (!message.empty()) s += ": " + message;
  return s;
}

}  // namespace slender::statics
