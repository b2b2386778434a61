// Continuing a failed solve: the configuration and load part of the way, the continuation in
// steps, the friction continuation from the frictionless robot and the land's from the robot
// without its pivot land (docs/statics.md).
#include "statics/detail/engine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <fmt/format.h>

#include "slender/core/units.hpp"
#include "slender/kinematics/cable_kinematics.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/statics/generalized_forces.hpp"
#include "slender/statics/walls.hpp"

namespace slender::statics::detail {

// The configuration a fraction λ of the way from `from` to `to`: θ of a 1-DoF section, and the
// bending sums θ·cos φ, θ·sin φ of a 2-DoF one, in proportion.
kinematics::SectionConfiguration blended(const model::RobotModel& model, const kinematics::SectionConfiguration& from,
                                         const kinematics::SectionConfiguration& to, double lambda) {
  auto out = to;
  for (size_t i = 0; i < out.size(); ++i) {
    if (model.sections()[i].dof == 1) {
      out[i].theta = (1 - lambda) * from[i].theta + lambda * to[i].theta;
      continue;
    }
    const double x = (1 - lambda) * from[i].theta * std::cos(from[i].phi) + lambda * to[i].theta * std::cos(to[i].phi);
    const double y = (1 - lambda) * from[i].theta * std::sin(from[i].phi) + lambda * to[i].theta * std::sin(to[i].phi);
    out[i].theta = std::hypot(x, y);
    out[i].phi = out[i].theta > 0 ? std::atan2(y, x) : to[i].phi;
  }
  return out;
}
// The load a fraction λ of the way from none to the target.

Load scaled(const Load& load, double lambda) {
  Load out = load;
  out.payload_mass *= lambda;
  out.tool_force_W *= lambda;
  out.tool_moment_W *= lambda;
  return out;
}

void record_fallback(StaticsResult& next, const StaticsResult& failed) {
  auto attempts = failed.summary.attempts;
  if (failed.status != Status::Converged) attempts.push_back(failed.brief_report());
  attempts.insert(attempts.end(), next.summary.attempts.begin(), next.summary.attempts.end());
  next.summary.attempts = std::move(attempts);
  next.summary.solves += failed.summary.solves;
  next.summary.warm_start = failed.summary.warm_start;
}

// The robot with every friction coefficient scaled by λ (0: frictionless).
model::RobotModel with_friction_scaled(const model::RobotModel& model, double lambda) {
  model::RobotDescription description = model.description();
  for (double& c : description.friction.coefficients) c *= lambda;
  return model::RobotModel::compile(description);
}

// The robot with every pivot land's width scaled by λ (0: no land).
model::RobotModel with_land_scaled(const model::RobotModel& model, double lambda) {
  model::RobotDescription description = model.description();
  for (auto& section : description.sections) section.joint_land *= lambda;
  return model::RobotModel::compile(description);
}

bool has_friction(const model::RobotModel& model) {
  const auto& c = model.friction().coefficients;
  return c[0] != 0.0 || c[1] != 0.0 || c[2] != 0.0;
}

}  // namespace slender::statics::detail
