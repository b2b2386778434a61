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
  auto at_least = [](int value, int least, const char* what) {
    if (value < least) throw InvalidArgument(fmt::format("{} must be at least {}, got {}", what, least, value));
  };
  at_least(line_search_halvings, 1, "line-search halvings");
  at_least(watchdog_steps, 0, "watchdog steps");
  at_least(limit_retries, 0, "limit retries");
  at_least(levenberg_marquardt_tries, 0, "Levenberg–Marquardt tries");
  at_least(stall_window, 1, "stall window");
  at_least(pseudo_time_steps, 0, "pseudo-time steps");
  at_least(continuation_first, 1, "continuation steps");
  if (continuation_most < continuation_first)
    throw InvalidArgument(fmt::format("continuation: the most steps ({}) must not be below the first ({})", continuation_most,
                                      continuation_first));
  auto positive = [](double value, const char* what) {
    if (!(value > 0) || !std::isfinite(value)) throw InvalidArgument(fmt::format("{} must be positive, got {}", what, value));
  };
  if (!(pretension_shortfall >= 0 && pretension_shortfall < 1))
    throw InvalidArgument(fmt::format("pretension shortfall must be in [0, 1) of the pretension, got {}", pretension_shortfall));
  positive(armijo, "Armijo constant");
  positive(watchdog_growth, "watchdog growth");
  positive(pseudo_time_initial, "initial pseudo-time step");
  positive(pseudo_time_least_damping, "pseudo-time damping");
  if (!(stall_ratio > 0 && stall_ratio <= 1)) throw InvalidArgument(fmt::format("stall ratio must be in (0, 1], got {}", stall_ratio));
  if (!(pseudo_time_growth > 1) || !std::isfinite(pseudo_time_growth))
    throw InvalidArgument(fmt::format("pseudo-time growth must be above 1, got {}", pseudo_time_growth));
  if (!(pseudo_time_rise >= 1) || !std::isfinite(pseudo_time_rise))
    throw InvalidArgument(fmt::format("pseudo-time rise must be at least 1, got {}", pseudo_time_rise));
  if (!(wall_activation_stiffness > 0) || !std::isfinite(wall_activation_stiffness))
    throw InvalidArgument(fmt::format("wall activation stiffness must be positive, got {} N/m", wall_activation_stiffness));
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
    case Status::Stalled: return "not converged (stalled)";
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

std::string StaticsResult::full_report() const {
  const Summary& m = summary;
  std::string s = brief_report() + "\n";
  std::string how = m.warm_start ? "warm start" : "cold start";
  if (m.friction_continuation_steps > 0)
    how += fmt::format(", then from the frictionless equilibrium, friction raised in {} steps", m.friction_continuation_steps);
  if (m.cold_restart) how += ", then cold from the even split";
  if (m.min_map_restart) how += ", then the min-map's active set";
  if (m.kinematic_start) how += ", then from the displacements' kinematic shape";
  if (m.continuation_steps > 0) how += fmt::format(", then a continuation in {} steps", m.continuation_steps);
  s += fmt::format("  reached by     {} ({} solve{})\n", how, m.solves, m.solves == 1 ? "" : "s");
  s += fmt::format("  last solve     {} Newton steps, {} line-search halvings, {} Levenberg–Marquardt steps, {} watchdog steps\n",
                   m.newton_steps, m.line_search_backtracks, m.levenberg_marquardt_steps, m.watchdog_steps);
  if (m.pseudo_time_steps > 0)
    s += fmt::format("  pseudo-time    {} steps ({} retried shorter), Δτ at the end {:.3g}\n", m.pseudo_time_steps,
                     m.pseudo_time_rejections, m.final_pseudo_time);
  for (const auto& why : m.stall_reasons) s += "  handed over    " + why + "\n";
  for (const auto& a : m.attempts) s += "  failed before  " + a + "\n";
  int locked = 0;
  for (bool b : at_limit) locked += b;
  s += fmt::format("  interlocks     {} coordinates at a limit\n", locked);
  for (const auto& c : wall_contacts)
    s += fmt::format("  wall contact   disk {} on the {}: {:.4g} N, gap {:.2e} m\n", c.disk, c.wall_name, c.force, c.gap);
  if (std::isfinite(min_wall_gap) && wall_contacts.empty())
    s += fmt::format("  walls          least gap {:.4f} mm (disk {})\n", 1e3 * min_wall_gap, min_wall_gap_disk);
  if (!slack_cables.empty()) {
    s += "  slack          ";
    for (size_t i = 0; i < slack_cables.size(); ++i) s += (i ? ", " : "") + slack_cables[i];
    s += "\n";
  }
  return s;
}

}  // namespace slender::statics
