#include "slender/statics/stiffness.hpp"

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/statics/solvers.hpp"

namespace slender::statics {

const char* to_string(Hold hold) { return hold == Hold::Displacement ? "displacement" : "tension"; }

StiffnessSweep stiffness_sweep(const model::RobotModel& model, const kinematics::SectionConfiguration& shape,
                               const std::vector<double>& payload_masses, Hold hold,
                               const std::vector<FrictionDirection>& directions, const Options& options) {
  for (double m : payload_masses)
    if (!(m >= 0)) throw InvalidArgument(fmt::format("payload must be zero or positive, got {} kg", m));
  StiffnessSweep sweep;
  sweep.unloaded = solve_inverse(model, shape, {}, directions, options);
  if (sweep.unloaded.status != Status::Converged) {
    sweep.message = "the unloaded shape: " + sweep.unloaded.brief_report();
    return sweep;
  }
  const Vector3 p0 = sweep.unloaded.X_WT.translation();
  sweep.ok = true;
  for (double m : payload_masses) {
    Load load;
    load.payload_mass = m;
    DeflectionPoint point;
    point.payload_mass = m;
    point.result = hold == Hold::Displacement
                       ? solve_forward_displacement(model, sweep.unloaded.displacements, load, directions,
                                                    sweep.unloaded.joint_angles, options)
                       : solve_forward_tension(model, sweep.unloaded.tensions, load, directions,
                                               sweep.unloaded.joint_angles, options);
    point.displacement_W = point.result.X_WT.translation() - p0;
    point.deflection = point.displacement_W.norm();
    point.max_tension = point.result.tensions.maxCoeff();
    if (point.result.status != Status::Converged && sweep.ok) {
      sweep.ok = false;
      sweep.message = fmt::format("payload {:.1f} g: {}", m * 1e3, point.result.brief_report());
    }
    sweep.points.push_back(std::move(point));
  }
  return sweep;
}

}  // namespace slender::statics
