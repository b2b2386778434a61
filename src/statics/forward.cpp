// The forward statics: the shape under given tensions, displacements or a mixed hold of the two
// (docs/statics.md).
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

namespace slender::statics {

using namespace detail;

StaticsResult solve_forward_tension(const model::RobotModel& model, const VectorX& tensions, const Load& load,
                                    const std::vector<FrictionDirection>& directions, const VectorX& q_start,
                                    const Options& options, Workspace* workspace) {
  if (tensions.size() != model.cable_count())
    throw InvalidArgument(fmt::format("expected {} tensions, got {}", model.cable_count(), tensions.size()));
  for (int k = 0; k < tensions.size(); ++k)
    if (!std::isfinite(tensions[k]) || tensions[k] < 0)
      throw InvalidArgument(fmt::format("tension of cable {} must be zero or positive, got {} N", model.cables()[k].name, tensions[k]));
  check_start(model, q_start);
  auto once_on = [&](const model::RobotModel& robot, const VectorX& T, const Load& l, const VectorX& start,
                     bool pseudo_time = false) {
    Problem p{Mode::Tension, robot, l, directions, direction_mask(directions), T, {}, {}};
    p.pseudo_time = pseudo_time;
    const State s{start, T, limits_at(robot, start), {}, {}};
    StaticsResult r = solve(p, s, options, workspace);
    if (r.is_converged()) return r;
    // A start far from the equilibrium (a load added to a held shape folds it onto its
    // interlocks): the min-map's guess from the start's residual.
    p.keep_start_set = false;
    StaticsResult again = solve(p, s, options, workspace);
    again.iterations += r.iterations;
    record_fallback(again, r);
    again.summary.min_map_restart = true;
    return again;
  };
  auto once = [&](const VectorX& T, const Load& l, const VectorX& start, bool pseudo_time = false) {
    return once_on(model, T, l, start, pseudo_time);
  };
  StaticsResult r = once(tensions, load, q_start);
  if (!options.fallbacks) return r;
  if (!r.is_converged() && has_land(model)) {
    r = continue_land(model, std::move(r), options, [&](const model::RobotModel& robot, const StaticsResult* start) {
      return start ? once_on(robot, tensions, load, start->joint_angles)
                   : solve_forward_tension(robot, tensions, load, directions, q_start, options, workspace);
    });
    if (r.is_converged()) return r;
  }
  // Still no equilibrium (e.g. from straight to the C-c shape, where the body's interlocks are
  // reached in an order Newton cannot follow): continue from every cable at its pretension and no
  // load to the given tensions and load, each step started at the last one's equilibrium. The
  // equilibrium returned is the one this continuation reaches.
  if (!r.is_converged()) {
    VectorX pretension(model.cable_count());
    for (int k = 0; k < model.cable_count(); ++k) pretension[k] = std::min(model.cables()[k].pretension, tensions[k]);
    r = continue_in_steps(std::move(r), options, [&](double lambda, const StaticsResult* previous) {
      return once((1 - lambda) * pretension + lambda * tensions, scaled(load, lambda),
                  previous ? previous->joint_angles : q_start);
    });
  }
  // After the tension continuation (from straight to C-c it converges where the friction
  // continuation first would cost 250 iterations instead of 109).
  if (!r.is_converged() && r.status != Status::Infeasible && options.friction_continuation && has_friction(model)) {
    r = continue_friction(model, std::move(r), options, nullptr,
                          [&](const model::RobotModel& robot, const StaticsResult* start) {
                            return once_on(robot, tensions, load, start ? start->joint_angles : q_start);
                          });
  }
  if (!r.is_converged() && r.status != Status::Infeasible && options.pseudo_time_steps > 0) {
    StaticsResult pt = once(tensions, load, q_start, true);  // last resort: pseudo-time steps
    pt.iterations += r.iterations;
    record_fallback(pt, r);
    r = std::move(pt);
  }
  return r;
}

namespace {

// The tension each cable's stretch gives at q for displacements u: max(0, (u + ΔL(q))/c(q)).
VectorX spring_tensions(const model::RobotModel& model, const VectorX& u, const Load& load,
                        const std::vector<FrictionDirection>& directions, const VectorX& q) {
  ConfigurationTerms terms;
  evaluate_terms(model, q, load, direction_mask(directions), false, terms);
  VectorX T(model.cable_count());
  for (int k = 0; k < model.cable_count(); ++k)
    T[k] = std::max(0.0, (u[k] + terms.delta_L[k]) / stretch_compliance(model, terms, k, directions[k]));
  return T;
}

StaticsResult forward_displacement(const model::RobotModel& model, const VectorX& displacements, const Load& load,
                                   const std::vector<FrictionDirection>& directions, const VectorX& q_start,
                                   const VectorX* tensions_start, const VectorX* lambda_start, const Options& options,
                                   Workspace* workspace, const std::vector<bool>* on_tension = nullptr,
                                   const VectorX* held_tensions = nullptr) {
  if (displacements.size() != model.cable_count())
    throw InvalidArgument(fmt::format("expected {} displacements, got {}", model.cable_count(), displacements.size()));
  for (int k = 0; k < displacements.size(); ++k)
    if (!std::isfinite(displacements[k]))
      throw InvalidArgument(fmt::format("displacement of cable {} is not a finite number", model.cables()[k].name));
  check_start(model, q_start);
  validate_directions(model, directions);
  auto once_on = [&](const model::RobotModel& robot, const VectorX& u, const Load& l, const VectorX& q0,
                     const VectorX* T0, const VectorX* lambda0, const VectorX* held, bool pseudo_time = false) {
    // The min-map's first guess: from straight it leads to the equilibrium the inverse solved
    // for, where the start's set can lead to another one.
    Problem p{Mode::Displacement, robot, l, directions, direction_mask(directions), u, {}, {}, false};
    p.pseudo_time = pseudo_time;
    const bool given = T0 && T0->size() == model.cable_count();
    if (on_tension) {
      p.on_tension = *on_tension;
      p.held_tensions = *held;
    }
    State s{q0, given ? *T0 : spring_tensions(robot, u, l, directions, q0), limits_at(robot, q0), {}, {}};
    if (!given && on_tension)
      for (int k = 0; k < model.cable_count(); ++k)
        if ((*on_tension)[k]) s.tensions[k] = (*held)[k];
    if (lambda0) s.lambda = *lambda0;
    StaticsResult r = solve(p, s, options, workspace);
    r.summary.warm_start = given;
    return r;
  };
  auto once = [&](const VectorX& u, const Load& l, const VectorX& q0, const VectorX* T0, const VectorX* lambda0,
                  const VectorX* held, bool pseudo_time = false) {
    return once_on(model, u, l, q0, T0, lambda0, held, pseudo_time);
  };
  StaticsResult r = once(displacements, load, q_start, tensions_start, lambda_start, held_tensions);
  if (!options.fallbacks) return r;
  if (!r.is_converged() && has_land(model)) {
    r = continue_land(model, std::move(r), options, [&](const model::RobotModel& robot, const StaticsResult* start) {
      return start ? once_on(robot, displacements, load, start->joint_angles, &start->tensions, &start->wall_multipliers,
                             held_tensions)
                   : forward_displacement(robot, displacements, load, directions, q_start, tensions_start, lambda_start,
                                          options, workspace, on_tension, held_tensions);
    });
    if (r.is_converged()) return r;
  }
  if (!r.is_converged() && !tensions_start) {
    // From the kinematic shape of the displacements instead (the even split whose cable length
    // changes are nearest −u): the cables are stiff, so the equilibrium lies near it, where from
    // straight a displacement of millimetres means tensions of kilonewtons at the first iterate.
    VectorX weights = VectorX::Ones(model.cable_count());
    if (on_tension)
      for (int k = 0; k < model.cable_count(); ++k) weights[k] = (*on_tension)[k] ? 0.0 : 1.0;
    const VectorX q_kinematic = kinematics::even_split_nearest_length_changes(model, -displacements, weights);
    StaticsResult kinematic = once(displacements, load, q_kinematic, nullptr, nullptr, held_tensions);
    if (kinematic.is_converged()) {
      kinematic.iterations += r.iterations;
      record_fallback(kinematic, r);
      kinematic.summary.kinematic_start = true;
      return kinematic;
    }
  }
  // Far from the start Newton can stall; then continue the displacements and the load from a
  // fraction of the way in steps, each warm-started from the last (the equilibrium reached is the
  // one this continuation from the start leads to).
  if (!r.is_converged()) {
    r = continue_in_steps(std::move(r), options, [&](double lambda, const StaticsResult* previous) {
      // A cable held on tension goes there from its pretension.
      VectorX held;
      if (held_tensions) {
        held = *held_tensions;
        for (int k = 0; k < model.cable_count(); ++k)
          held[k] = (1 - lambda) * std::min(model.cables()[k].pretension, held[k]) + lambda * held[k];
      }
      return once(lambda * displacements, scaled(load, lambda), previous ? previous->joint_angles : q_start,
                  previous ? &previous->tensions : nullptr, previous ? &previous->wall_multipliers : nullptr,
                  held_tensions ? &held : nullptr);
    });
  }
  // After the displacement continuation, as in the tension solve.
  if (!r.is_converged() && options.friction_continuation && has_friction(model)) {
    r = continue_friction(model, std::move(r), options, nullptr,
                          [&](const model::RobotModel& robot, const StaticsResult* start) {
                            return start ? once_on(robot, displacements, load, start->joint_angles, &start->tensions,
                                                   &start->wall_multipliers, held_tensions)
                                         : once_on(robot, displacements, load, q_start, tensions_start, lambda_start,
                                                   held_tensions);
                          });
  }
  if (!r.is_converged() && options.pseudo_time_steps > 0) {
    // Last resort: pseudo-time steps from the start.
    StaticsResult pt = once(displacements, load, q_start, tensions_start, lambda_start, held_tensions, true);
    pt.iterations += r.iterations;
    record_fallback(pt, r);
    r = std::move(pt);
  }
  return r;
}

}  // namespace

StaticsResult solve_forward_displacement(const model::RobotModel& model, const VectorX& displacements,
                                         const Load& load, const std::vector<FrictionDirection>& directions,
                                         const VectorX& q_start, const Options& options, Workspace* workspace) {
  return forward_displacement(model, displacements, load, directions, q_start, nullptr, nullptr, options, workspace);
}

namespace {

StaticsResult forward_hold(const model::RobotModel& model, const MixedHold& hold, const Load& load,
                           const std::vector<FrictionDirection>& directions, const VectorX& q_start,
                           const StaticsResult* start, const Options& options, Workspace* workspace) {
  const int m = model.cable_count();
  if (static_cast<int>(hold.cables.size()) != m)
    throw InvalidArgument(fmt::format("hold: expected a hold for each of the {} cables, got {}", m, hold.cables.size()));
  std::vector<bool> on_tension(m);
  bool any_displacement = false;
  for (int k = 0; k < m; ++k) {
    on_tension[k] = hold.cables[k] == CableHold::Tension;
    any_displacement |= !on_tension[k];
  }
  VectorX u = VectorX::Zero(m), T = VectorX::Zero(m);
  for (int k = 0; k < m; ++k) {
    const auto& cable = model.cables()[k];
    if (on_tension[k]) {
      if (hold.tensions.size() != m)
        throw InvalidArgument(fmt::format("hold: cable {} is held on tension, but {} tensions were given for {} cables",
                                          cable.name, hold.tensions.size(), m));
      T[k] = hold.tensions[k];
      if (!std::isfinite(T[k]) || T[k] < 0)
        throw InvalidArgument(fmt::format("tension of cable {} must be zero or positive, got {} N", cable.name, T[k]));
      if (T[k] > cable.rated_load)
        throw InvalidArgument(fmt::format("tension of cable {} is {} N, above its rated load {} N", cable.name, T[k],
                                          cable.rated_load));
    } else {
      if (hold.displacements.size() != m)
        throw InvalidArgument(fmt::format("hold: cable {} is held on displacement, but {} displacements were given for {} cables",
                                          cable.name, hold.displacements.size(), m));
      u[k] = hold.displacements[k];
    }
  }
  if (!any_displacement) {
    const VectorX& q0 = start ? start->joint_angles : q_start;
    return solve_forward_tension(model, T, load, directions, q0, options, workspace);
  }
  StaticsResult r = start ? forward_displacement(model, u, load, directions, start->joint_angles, &start->tensions,
                                                 &start->wall_multipliers, options, workspace, &on_tension, &T)
                          : forward_displacement(model, u, load, directions, q_start, nullptr, nullptr, options, workspace,
                                                 &on_tension, &T);
  if (std::find(on_tension.begin(), on_tension.end(), true) != on_tension.end()) r.control_mode = "mixed";
  return r;
}

}  // namespace

StaticsResult solve_forward(const model::RobotModel& model, const MixedHold& hold, const Load& load,
                            const std::vector<FrictionDirection>& directions, const VectorX& q_start,
                            const Options& options, Workspace* workspace) {
  return forward_hold(model, hold, load, directions, q_start, nullptr, options, workspace);
}

StaticsResult solve_forward(const model::RobotModel& model, const MixedHold& hold, const Load& load,
                            const std::vector<FrictionDirection>& directions, const StaticsResult& start,
                            const Options& options, Workspace* workspace) {
  return forward_hold(model, hold, load, directions, start.joint_angles, &start, options, workspace);
}

StaticsResult solve_forward_displacement(const model::RobotModel& model, const VectorX& displacements,
                                         const Load& load, const std::vector<FrictionDirection>& directions,
                                         const StaticsResult& start, const Options& options, Workspace* workspace) {
  return forward_displacement(model, displacements, load, directions, start.joint_angles, &start.tensions,
                              &start.wall_multipliers, options, workspace);
}

StaticsResult solve_forward_taut(const model::RobotModel& model, const VectorX& displacements, const Load& load,
                                 const std::vector<FrictionDirection>& directions, const StaticsResult& start,
                                 double floor_share, const Options& options,
                                 std::vector<std::string>* floored) {
  if (!(floor_share >= 0.0 && floor_share <= 1.0))
    throw InvalidArgument(fmt::format("tension floor: the share of each cable's pretension must lie in [0, 1], got {}",
                                      floor_share));
  const int m = model.cable_count();
  MixedHold hold;
  hold.cables.assign(m, CableHold::Displacement);
  hold.displacements = displacements;
  hold.tensions = VectorX::Zero(m);
  StaticsResult r = solve_forward_displacement(model, displacements, load, directions, start, options);
  if (floored) floored->clear();
  // A load cell reads to a fraction of a newton; below its floor by less than this is on it.
  constexpr double kFloorTolerance = 1e-6;  // [N]
  for (int round = 0; round < m && r.is_converged() && floor_share > 0.0; ++round) {
    bool moved = false;
    for (int k = 0; k < m; ++k) {
      const double floor = floor_share * model.cables()[k].pretension;
      if (hold.cables[k] == CableHold::Displacement && r.tensions[k] < floor - kFloorTolerance) {
        hold.cables[k] = CableHold::Tension;
        hold.tensions[k] = floor;
        if (floored) floored->push_back(model.cables()[k].name);
        moved = true;
      }
    }
    if (!moved) break;
    r = solve_forward(model, hold, load, directions, r, options);
  }
  return r;
}

}  // namespace slender::statics
