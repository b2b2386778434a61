#include "slender/statics/statics_types.hpp"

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
