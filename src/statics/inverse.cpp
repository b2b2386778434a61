// The inverse statics: the tensions and the joint split that hold a section configuration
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

namespace {

// Direction in the section's plane in which a cable pulls it: +y lever for 1-DoF sections,
// the hole's phase for 2-DoF ones.
double cable_alignment(const model::RobotModel& model, int cable, const kinematics::SectionBend& bend, int dof) {
  const auto& hole = model.cables()[cable].pieces.back().hole_xy;
  if (dof == 1) return bend.theta >= 0 ? hole.y() : -hole.y();
  return hole.x() * std::cos(bend.phi) + hole.y() * std::sin(bend.phi);
}

StaticsResult solve_inverse_once(const model::RobotModel& model, const kinematics::SectionConfiguration& configuration,
                                 const Load& load, const std::vector<FrictionDirection>& directions,
                                 const Options& options, const StaticsResult* warm_start, Workspace* workspace,
                                 bool pseudo_time = false) {
  const VectorX q_even = kinematics::joints_from_sections(model, configuration);
  Problem p{Mode::Inverse, model, load, directions, direction_mask(directions), {}, {}, {}};
  p.pseudo_time = pseudo_time;
  validate_directions(model, directions);
  p.section_cables.resize(model.section_count());
  for (int k = 0; k < model.cable_count(); ++k) p.section_cables[model.cables()[k].section].push_back(k);
  // Section-sum rows: 1-DoF sections one (towards y); 2-DoF sections two (towards x, towards y).
  for (int sec = 0; sec < model.section_count(); ++sec) {
    const auto& section = model.sections()[sec];
    const auto sums = kinematics::section_sums(model, q_even, sec);
    ConstraintRow towards_x{sec, {}, sums.towards_x}, towards_y{sec, {}, sums.towards_y};
    for (int jj = section.first_joint; jj < section.first_joint + section.joint_count; ++jj) {
      const auto& j = model.joints()[jj];
      if (j.axis == model::JointAxis::X) towards_y.coordinates.push_back(j.coordinate);
      if (j.axis == model::JointAxis::Y) towards_x.coordinates.push_back(j.coordinate);
      if (j.axis == model::JointAxis::XY) {
        towards_x.coordinates.push_back(j.coordinate);
        towards_y.coordinates.push_back(j.coordinate + 1);
      }
    }
    if (!towards_x.coordinates.empty()) p.rows.push_back(towards_x);
    if (!towards_y.coordinates.empty()) p.rows.push_back(towards_y);
    const int cables_here = static_cast<int>(p.section_cables[sec].size());
    if (cables_here < section.dof)
      throw InvalidArgument(fmt::format("section {} has {} DoF but only {} cables anchored there: it cannot be held",
                                        sec + 1, section.dof, cables_here));
  }
  State s;
  s.q = warm_start ? warm_start->joint_angles : q_even;
  if (warm_start) check_start(model, s.q);
  if (warm_start) s.lambda = warm_start->wall_multipliers;
  s.tensions.resize(model.cable_count());
  s.driver.assign(model.cable_count(), false);
  for (int k = 0; k < model.cable_count(); ++k) s.tensions[k] = model.cables()[k].pretension;
  for (int sec = 0; sec < model.section_count(); ++sec) {
    auto cables = p.section_cables[sec];
    const int dof = model.sections()[sec].dof;
    // Drivers: the cables that pull most towards the commanded bend (cold), or the most tensioned (warm).
    std::sort(cables.begin(), cables.end(), [&](int a, int b) {
      if (warm_start && warm_start->tensions.size() == model.cable_count()) {
        const double ta = warm_start->tensions[a] - model.cables()[a].pretension;
        const double tb = warm_start->tensions[b] - model.cables()[b].pretension;
        if (ta != tb) return ta > tb;
      }
      return cable_alignment(model, a, configuration[sec], dof) > cable_alignment(model, b, configuration[sec], dof);
    });
    for (int i = 0; i < dof; ++i) {
      s.driver[cables[i]] = true;
      s.tensions[cables[i]] = warm_start && warm_start->tensions.size() == model.cable_count()
                                  ? std::max(warm_start->tensions[cables[i]], model.cables()[cables[i]].pretension)
                                  : model.cables()[cables[i]].pretension + 1.0;
    }
  }
  s.limit = limits_at(model, s.q);
  StaticsResult r = solve(p, s, options, workspace);
  r.summary.warm_start = warm_start != nullptr;
  return r;
}

}  // namespace

std::vector<FrictionDirection> uniform_directions(const model::RobotModel& model, FrictionDirection direction) {
  return std::vector<FrictionDirection>(model.cable_count(), direction);
}

StaticsResult solve_inverse(const model::RobotModel& model, const kinematics::SectionConfiguration& configuration,
                            const Load& load, const std::vector<FrictionDirection>& directions, const Options& options,
                            const StaticsResult* warm_start, Workspace* workspace) {
  StaticsResult r = solve_inverse_once(model, configuration, load, directions, options, warm_start, workspace);
  auto stalled = [&](const StaticsResult& result) {
    return options.fallbacks &&
           (result.status == Status::MaxIterations || result.status == Status::Singular || result.status == Status::Stalled);
  };
  if (stalled(r) && has_land(model)) {
    r = continue_land(model, std::move(r), options, [&](const model::RobotModel& robot, const StaticsResult* start) {
      return start ? solve_inverse_once(robot, configuration, load, directions, options, start, workspace)
                   : solve_inverse(robot, configuration, load, directions, options, warm_start, workspace);
    });
  }
  // Friction's kinks at straight passes (Options::friction_continuation): the same start without
  // friction, then friction raised in steps.
  if (stalled(r) && options.friction_continuation && has_friction(model)) {
    r = continue_friction(model, std::move(r), options, warm_start,
                          [&](const model::RobotModel& robot, const StaticsResult* start) {
                            return solve_inverse_once(robot, configuration, load, directions, options, start, workspace);
                          });
  }
  // Newton can stall far from the equilibrium (the backbone is weak against the cables and gravity,
  // so the split among a section's joints is ill-conditioned, and a tip section can buckle into a
  // zig-zag). Then start from the even split; then continue from the straight, unloaded arm in
  // steps, each warm-started from the last. (A continuation from the warm start's shape stalls
  // where the warm start did: at the target.)
  if (stalled(r) && warm_start) {
    StaticsResult cold = solve_inverse_once(model, configuration, load, directions, options, nullptr, workspace);
    cold.iterations += r.iterations;
    record_fallback(cold, r);
    cold.summary.cold_restart = true;
    r = std::move(cold);
  }
  if (stalled(r)) {
    const auto straight = kinematics::straight_configuration(model);
    r = continue_in_steps(std::move(r), options, [&](double lambda, const StaticsResult* previous) {
      return solve_inverse_once(model, blended(model, straight, configuration, lambda), scaled(load, lambda),
                                directions, options, previous, workspace);
    });
  }
  if (stalled(r) && options.pseudo_time_steps > 0) {
    // Last resort: pseudo-time steps from the warm start (or the even split).
    StaticsResult pt = solve_inverse_once(model, configuration, load, directions, options, warm_start, workspace, true);
    pt.iterations += r.iterations;
    record_fallback(pt, r);
    r = std::move(pt);
  }
  if (r.status != Status::Converged) {
    // Name the section whose cables ran out: the cable furthest beyond its rated load.
    int worst = -1;
    double worst_ratio = 1.0;
    for (int k = 0; k < model.cable_count(); ++k) {
      const double ratio = r.tensions[k] / model.cables()[k].rated_load;
      if (ratio > worst_ratio) {
        worst_ratio = ratio;
        worst = k;
      }
    }
    if (worst >= 0) {
      const auto& c = model.cables()[worst];
      if (r.status == Status::Infeasible) {
        // An equilibrium that needs more than a rating (or no spare set): proven, say where.
        r.message = fmt::format("section {} cannot be held: cable {} would need {:.1f} N, above its rated load {:.1f} N ({})",
                                c.section + 1, c.name, r.tensions[worst], c.rated_load, r.message);
      } else {
        // A solve that stopped short of an equilibrium proves nothing about the tensions its last
        // iterate had: it stays a failure, and says what it saw.
        r.message += fmt::format("; its last iterate had cable {} (section {}) at {:.1f} N, above its rated load "
                                 "{:.1f} N, but at no equilibrium",
                                 c.name, c.section + 1, r.tensions[worst], c.rated_load);
      }
    }
  }
  return r;
}

}  // namespace slender::statics
