#include "slender/statics/stiffness.hpp"

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/statics/solvers.hpp"

namespace slender::statics {

const char* to_string(Hold hold) { return hold == Hold::Displacement ? "displacement" : "tension"; }

StiffnessSweep stiffness_sweep(const model::RobotModel& model, const kinematics::SectionConfiguration& shape,
                               const std::vector<double>& payload_masses, Hold hold,
                               const std::vector<FrictionDirection>& directions, const Options& options,
                               double tension_floor) {
  for (double m : payload_masses)
    if (!(m >= 0)) throw InvalidArgument(fmt::format("payload must be zero or positive, got {} kg", m));
  StiffnessSweep sweep;
  sweep.unloaded = solve_inverse(model, shape, {}, directions, options);
  if (sweep.unloaded.status != Status::Converged) {
    sweep.message = "the unloaded shape: " + sweep.unloaded.brief_report();
    return sweep;
  }
  const Vector3 p0 = sweep.unloaded.X_WT.translation();
  sweep.status = SweepStatus::Complete;
  const VectorX straight = VectorX::Zero(model.coordinate_count());
  VectorX previous;  // the previous payload's loaded shape; empty for the first
  const auto converged = [](const StaticsResult& x) { return x.status == Status::Converged; };
  // Under tension hold the equilibrium need not be unique (model-notes §3): an unstable one is
  // not what the arm shows, so it is solved again like a failure. Under displacement hold an
  // unstable equilibrium is kept (and reported): switching would make the curve jump.
  const auto good = [&](const StaticsResult& x) {
    return converged(x) && (hold == Hold::Displacement || !x.stability_checked || x.stable);
  };
  for (double m : payload_masses) {
    Load load;
    load.payload_mass = m;
    DeflectionPoint point;
    point.payload_mass = m;
    std::vector<std::string> floored;
    const auto solve_from = [&](const VectorX& q_start) {
      if (hold == Hold::Tension)
        return solve_forward_tension(model, sweep.unloaded.tensions, load, directions, q_start, options);
      if (tension_floor == 0.0)
        return solve_forward_displacement(model, sweep.unloaded.displacements, load, directions, q_start, options);
      StaticsResult start = sweep.unloaded;  // its tensions, at the start's joint angles
      start.joint_angles = q_start;
      return solve_forward_taut(model, sweep.unloaded.displacements, load, directions, start, tension_floor, options,
                                &floored);
    };
    point.result = solve_from(sweep.unloaded.joint_angles);
    point.floored = floored;
    // A loaded point the unloaded start does not solve well is solved again from the previous
    // payload's shape, then from the straight arm: the first good result wins, else the first
    // converged one. The unloaded point is the reference, as solved.
    const auto retry = [&](const VectorX& q_start, const char* name) {
      if (good(point.result)) return;
      auto again = solve_from(q_start);
      if (good(again) || (!converged(point.result) && converged(again))) {
        point.result = std::move(again);
        point.start = name;
        point.floored = floored;
      }
    };
    if (m > kUnloadedPayload) {
      if (previous.size() > 0) retry(previous, "previous");
      retry(straight, "straight");
    }
    point.displacement_W = point.result.X_WT.translation() - p0;
    point.deflection = point.displacement_W.norm();
    point.max_tension = point.result.tensions.maxCoeff();
    if (point.result.status != Status::Converged && sweep.is_complete()) {
      sweep.status = SweepStatus::PointFailed;
      sweep.message = fmt::format("payload {:.1f} g: {}", m * 1e3, point.result.brief_report());
    }
    previous = point.result.joint_angles;
    sweep.points.push_back(std::move(point));
  }
  return sweep;
}

}  // namespace slender::statics
