// One semismooth Newton solve with its globalisation: line search on the merit, watchdog steps,
// Levenberg–Marquardt, stall detection and pseudo-transient continuation (docs/statics.md).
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

struct Workspace::Buffers {
  Evaluation e, et;
  System sys, st;
  State trial;
  ReducedSystem reduced;
};

Workspace::Workspace() : buffers_(std::make_unique<Buffers>()) {}

Workspace::~Workspace() = default;

namespace detail {

StaticsResult solve(Problem& p, State s, const Options& options, Workspace* workspace) {
  options.validate();
  validate_load(p.load);
  validate_directions(p.model, p.directions);
  const auto& model = p.model;
  const int nq = model.coordinate_count(), m = model.cable_count();
  const auto joint_of = joint_of_coordinate(model);
  const double tol_q = options.residual_tolerance, tol_c = options.constraint_tolerance;
  constexpr double kConstraintWeight = 1.0;  // N·m per rad, to compare constraint rows with Q rows

  if (p.mode == Mode::Hold && has_land(model))
    throw InvalidArgument("a hold with friction sticking at the holes does not model the pivot land yet "
                          "(docs/statics.md, \"The pivot land\"): solve the robot without joint_land_mm, or with the "
                          "motors on displacements (the sliding model)");
  validate_walls(p.load.walls);
  const int candidates = wall_candidate_count(model, p.load);
  if (s.lambda.size() != candidates) s.lambda.setZero(candidates);

  StaticsResult result;
  // Buffers for the current state and a trial step, kept across iterations and, with a caller's
  // workspace, across solves (no reallocation in a warm solve).
  Workspace local;
  Workspace::Buffers& b = (workspace ? *workspace : local).buffers();
  Evaluation& e = b.e;
  Evaluation& et = b.et;
  System& sys = b.sys;
  System& st = b.st;
  State& trial = b.trial;
  trial = s;
  std::set<std::vector<bool>> visited_driver_sets{s.driver};
  // (inverse) Of the converged choices of spare cables whose drivers do not all reach their
  // pretension, the one least below: its state, lowest driver and shortfall (a fraction).
  // The sections whose choice is kept (no more swaps) because their drivers can't all be held.
  State best_choice;
  int best_lowest = -1;
  double best_shortfall = std::numeric_limits<double>::infinity();
  std::vector<bool> frozen(model.section_count(), false);
  bool converged = false;
  int iteration = 0;
  int watchdog_budget = options.watchdog_steps;  // non-monotone full steps allowed per solve
  int limit_retries = options.limit_retries;     // convergences past an interlock handed back to the active set
  double pseudo_dt = 0.0;  // > 0: pseudo-transient continuation with this Δτ
  VectorX shift;           // its D/Δτ per coordinate
  StaticsResult::Summary summary;
  std::string past_limit;   // the last of them, said if the solve then fails
  std::string failure;
  Status failure_status = Status::MaxIterations;

  auto merit = [&](const System& sy) {
    return 0.5 * (sy.F.head(nq).squaredNorm() + (kConstraintWeight * sy.F.tail(sy.F.size() - nq)).squaredNorm());
  };
  auto residual_of = [&](const System& sy) {
    double r = 0;
    for (int c : sy.free_coordinates) {
      if (std::isnan(sy.F[c])) return std::numeric_limits<double>::infinity();  // never read as converged
      r = std::max(r, std::abs(sy.F[c]));
    }
    return r;
  };
  const int constraint_end = nq + static_cast<int>(p.rows.size());
  // "residual r N·m", and the other rows where they are what is unmet: a stall with the free joints
  // balanced (or all on interlocks) is still a stall, and its message says which rows it is in.
  auto residual_text = [&](const System& sy) {
    std::string text = fmt::format("residual {:.3e} N·m", residual_of(sy));
    const double sums = max_abs(sy.F, nq, constraint_end);
    const double cables = max_abs(sy.F, constraint_end, static_cast<int>(sy.F.size())) / kCableRowWeight;
    if (sums > tol_c) text += fmt::format(", a section sum {:.3e} rad off", sums);
    if (cables > tol_q / kCableRowWeight) text += fmt::format(", a cable's tension {:.3e} N off its stretch's", cables);
    return text;
  };
  auto is_small = [&](const System& sy) {
    // Free joints balanced, locked joints exactly on their limits, section sums met, every tension
    // its cable's stretch (to tol_q/kCableRowWeight: 1e-8 N at the default tolerance).
    return residual_of(sy) <= tol_q && max_abs(sy.F, 0, nq) <= std::max(tol_q, 1e-14) &&
           max_abs(sy.F, nq, constraint_end) <= tol_c &&
           max_abs(sy.F, constraint_end, static_cast<int>(sy.F.size())) <= tol_q;
  };
  // Values, active set and residual at a state; its Jacobian only when a step is taken from it.
  auto prepare = [&](State& state, Evaluation& ev, System& sy) {
    evaluate_values(p, state, ev);
    apply_walls(p, options, state, ev, true);
    update_active_set(p, joint_of, state, ev.Q, ev.land_capacity);
    apply_land(p, state, ev);
    build_residual(p, state, ev, joint_of, sy);
  };
  auto linearize = [&](const State& state, Evaluation& ev, System& sy) {
    if (sy.has_jacobian) return;
    evaluate_derivatives(p, state, ev);
    build_jacobian(p, state, ev, sy);
  };
  // Stagnation: the merit ten iterations ago, to stop a solve that no longer makes progress.
  std::vector<double> merit_history;

  if (!p.keep_start_set) {
    prepare(s, e, sys);
  } else {
    evaluate_values(p, s, e);
    // The walls' min-map even here: a warm start's contacts stay (λ > 0), and a disk the new
    // problem puts through a wall comes onto it.
    apply_walls(p, options, s, e, true);
    start_land_sides(model, s, e.Q, e.land_capacity);
    free_least_pressing(p, joint_of, s, e.Q, e.land_capacity);
    apply_land(p, s, e);
    build_residual(p, s, e, joint_of, sys);
  }
  while (true) {
    if (is_small(sys)) {
      // Converged on this active set. The inverse's spare cables: the driver furthest below its
      // pretension becomes a spare, a spare of its section drives.
      bool changed = false;
      if (p.mode == Mode::Inverse) {
        {
          // This choice's lowest driver outside the frozen sections, for the case that no choice
          // holds every cable (below).
          int lowest = -1;
          double shortfall = 0.0;  // as a fraction of its pretension
          for (int k = 0; k < m; ++k) {
            const double below = (model.cables()[k].pretension - s.tensions[k]) / model.cables()[k].pretension;
            if (s.driver[k] && !frozen[model.cables()[k].section] && below > shortfall) {
              shortfall = below;
              lowest = k;
            }
          }
          if (lowest >= 0 && shortfall < best_shortfall) {
            best_shortfall = shortfall;
            best_lowest = lowest;
            best_choice = s;
          }
        }
        // In every section but the frozen ones, the driver furthest below its pretension becomes
        // a spare and a spare of that section drives.
        for (int sec = 0; sec < model.section_count() && failure.empty(); ++sec) {
          if (frozen[sec]) continue;
          int low = -1;
          double low_by = 1e-9;
          for (int k : p.section_cables[sec]) {
            const double below = model.cables()[k].pretension - s.tensions[k];
            if (s.driver[k] && below > low_by) {
              low_by = below;
              low = k;
            }
          }
          if (low < 0) continue;
          int replacement = -1;
          for (int other : p.section_cables[sec])
            if (!s.driver[other]) {
              replacement = other;
              break;
            }
          if (replacement < 0) {
            failure = fmt::format("section {} cannot be held: cable {} would need {:.2f} N, below its pretension {:.1f} N",
                                  sec + 1, model.cables()[low].name, model.cables()[low].pretension - low_by,
                                  model.cables()[low].pretension);
            break;
          }
          s.driver[low] = false;
          s.tensions[low] = model.cables()[low].pretension;
          s.driver[replacement] = true;
          changed = true;
        }
        // A choice of spares seen before: no choice holds every driver at or above its pretension
        // (a section whose bend points along one of its cables, where the friction and the walls
        // couple the sections: each choice leaves another driver a little below). Of the choices
        // seen, the one whose lowest driver is least below is an equilibrium with every cable taut
        // if that is within Options::pretension_shortfall of its pretension: that driver's section
        // keeps its choice (the result says so), the others go on choosing theirs.
        if (failure.empty() && changed && !visited_driver_sets.insert(s.driver).second) {
          const auto& c = model.cables()[best_lowest];
          if (best_shortfall <= options.pretension_shortfall) {
            s = best_choice;
            frozen[c.section] = true;
            visited_driver_sets = {s.driver};
            best_shortfall = std::numeric_limits<double>::infinity();
            merit_history.clear();
            prepare(s, e, sys);
            continue;
          }
          failure = fmt::format("no choice of spare cables keeps every tension at or above its pretension (the closest "
                                "leaves cable {} at {:.2f} N, {:.0f} % below its pretension {:.1f} N)",
                                c.name, best_choice.tensions[best_lowest], 100 * best_shortfall, c.pretension);
        }
        if (!failure.empty()) {
          failure_status = Status::Infeasible;
          break;
        }
      }
      if (!changed) {
        // An equilibrium with a joint past its interlock is no answer (a section sum can hold a
        // coordinate there when its row's active set is wrong). At a loose residual tolerance a
        // free joint can also have converged a hair past its limit before the active set caught
        // it: let the active set take it and go on, a few times, before saying so.
        int past = -1;
        for (int c = 0; c < nq && past < 0; ++c) {
          const auto& j = model.joints()[joint_of[c]];
          if (s.q[c] > j.upper_of(c - j.coordinate) + 1e-9 || s.q[c] < j.lower_of(c - j.coordinate) - 1e-9) past = c;
        }
        if (past >= 0 && limit_retries > 0 && iteration < options.max_iterations) {
          --limit_retries;
          // Should the steps that follow fail, this is what to say.
          past_limit = fmt::format("the equilibrium found puts {} at {:.4f}°, beyond its interlock",
                                   kinematics::joint_label(model, joint_of[past]), units::rad_to_deg(s.q[past]));
          // The active set of this state, not of the last step's: the min-map puts the joint on
          // its interlock (and frees instead what its section sum can hold). A Newton step on the
          // old set first would only raise the merit from its converged value and stall.
          merit_history.clear();
          prepare(s, e, sys);
          continue;
        }
        if (past >= 0)
          failure = fmt::format("the equilibrium found puts {} at {:.4f}°, beyond its interlock",
                                kinematics::joint_label(model, joint_of[past]), units::rad_to_deg(s.q[past]));
        converged = failure.empty();
        break;
      }
      merit_history.clear();  // the spares changed: a new problem
      prepare(s, e, sys);
      continue;
    }
    if (pseudo_dt <= 0 && iteration >= options.max_iterations) break;
    ++iteration;
    linearize(s, e, sys);
    if (sys.J.rows() != sys.J.cols()) {
      failure = fmt::format("internal: {} equations for {} unknowns", sys.J.rows(), sys.J.cols());
      failure_status = Status::Singular;
      break;
    }
    // A trial from s along step, scaled; its values, active set and merit in (trial, et, st).
    auto try_step = [&](const VectorX& step, double scale) {
      trial.q = s.q + scale * step.head(nq);
      for (int c = 0; c < nq; ++c)  // exactly onto a limit, not a rounding error past it
        if (s.limit[c] != Limit::Free && scale == 1.0) trial.q[c] = held_value(model, joint_of, c, s.limit[c]);
      const int nc = static_cast<int>(sys.unknown_cables.size());
      for (int u = 0; u < nc; ++u)
        trial.tensions[sys.unknown_cables[u]] = s.tensions[sys.unknown_cables[u]] + scale * step[nq + u];
      trial.lambda = s.lambda;
      for (int a = 0; a < sys.contacts; ++a) trial.lambda[e.contacts[a]] = s.lambda[e.contacts[a]] + scale * step[nq + nc + a];
      // A hold's holes at the trial start from the state's slips, not from whatever trial (or
      // earlier solve, with a caller's workspace) that buffer last held: the path does not depend
      // on the workspace.
      if (p.mode == Mode::Hold) start_holes_from(e, et);
      prepare(trial, et, st);
      return merit(st);
    };
    // Step limit on the free coordinates (locked ones move onto their limits).
    auto step_scale = [&](const VectorX& step) {
      double biggest = 0;
      for (int c : sys.free_coordinates) biggest = std::max(biggest, std::abs(step[c]));
      return biggest > options.max_step ? options.max_step / biggest : 1.0;
    };
    auto accept = [&] {
      s = trial;
      std::swap(e, et);
      std::swap(sys, st);
      if (options.progress) options.progress(iteration, residual_of(sys));
    };
    const double f0 = merit(sys);
    trial = s;
    if (pseudo_dt > 0) {
      // Pseudo-transient continuation: the implicit Euler step of the arm's overdamped motion
      // D·q̇ = Q(q), i.e. Q(q) − D/Δτ·(q − q_k) = 0 linearised at q_k: it goes downhill in the
      // arm's energy from wherever it is, through the stretches where the residual's merit has a
      // local minimum that is no equilibrium. D/Δτ → 0 as Δτ grows: Newton's steps at the end.
      ++summary.pseudo_time_steps;
      shift.setZero(nq);
      for (int c : sys.free_coordinates)
        shift[c] = std::max(std::abs(e.dQ_dq(c, c)), options.pseudo_time_least_damping) / pseudo_dt;
      for (int c : sys.free_coordinates) sys.J(c, c) -= shift[c];
      // A wall a rim has gone through is approached at the same pace, Δτ/(1 + Δτ) of its gap per
      // step: asked to close all of it at once while the damping holds the arm back, the step
      // would give the contact an unbounded force.
      const double pace = pseudo_dt / (1 + pseudo_dt);
      sys.F.tail(sys.contacts) *= pace;
      VectorX step = newton_step(sys, nq, b.reduced);
      const double r0 = std::sqrt(2 * f0);
      double r1 = HUGE_VAL;
      if (step.allFinite() && (sys.J * step + sys.F).norm() <= 1e-6 * (1 + sys.F.norm())) {
        r1 = std::sqrt(2 * try_step(step, step_scale(step)));
      } else {
        // Contacts and section sums that hold the same motion twice (a section lying along a
        // wall) make the system singular: the least-squares step of the same system instead.
        levenberg_marquardt(sys, nq, b.reduced, options.max_step, options.levenberg_marquardt_tries,
                            [&](const VectorX& lm_step) {
                              r1 = std::sqrt(2 * try_step(lm_step, 1.0));
                              return r1 <= options.pseudo_time_rise * std::max(r0, 1e-300);
                            });
      }
      sys.F.tail(sys.contacts) /= pace;
      for (int c : sys.free_coordinates) sys.J(c, c) += shift[c];
      if (!(r1 <= options.pseudo_time_rise * std::max(r0, 1e-300))) {
        pseudo_dt /= options.pseudo_time_growth;  // too long a pseudo-time step: shorter
        ++summary.pseudo_time_rejections;
      } else {
        pseudo_dt *= std::clamp(r0 / std::max(r1, 1e-300), 1.0 / options.pseudo_time_growth, options.pseudo_time_growth);
        accept();
      }
      summary.final_pseudo_time = pseudo_dt;
      if (summary.pseudo_time_steps >= options.pseudo_time_steps || !(pseudo_dt > 1e-300)) {
        failure = fmt::format("stalled at {}: {} pseudo-time steps reached no equilibrium (Δτ {:.2e})",
                              residual_text(sys), summary.pseudo_time_steps, pseudo_dt);
        failure_status = Status::Stalled;
        break;
      }
      continue;
    }
    // The first stall hands over to the pseudo-time steps (when allowed), the second stops.
    auto stall = [&](const std::string& why) {
      if (p.pseudo_time && options.pseudo_time_steps > 0 && summary.pseudo_time_steps == 0) {
        pseudo_dt = options.pseudo_time_initial;
        summary.stall_reasons.push_back(why);
        merit_history.clear();
        return false;
      }
      failure = why;
      failure_status = Status::Stalled;
      return true;
    };
    const VectorX delta = newton_step(sys, nq, b.reduced);
    // A singular system (contacts and section sums that hold the same motion twice, a section
    // that its cables cannot move): no Newton step, the Levenberg–Marquardt steps below.
    const bool singular = !delta.allFinite() || (sys.J * delta + sys.F).norm() > 1e-6 * (1 + sys.F.norm());
    double a = singular ? 0.0 : step_scale(delta);
    bool decreased = false;
    for (int tries = 0; tries < (singular ? 0 : options.line_search_halvings); ++tries, a *= 0.5) {
      const double f = try_step(delta, a);
      // A full step that changes the active set (interlocks, walls) is taken unless it makes the
      // residual much worse (a watchdog: the merit is not smooth across such a change).
      const bool set_changed = a == 1.0 && (trial.limit != s.limit || trial.land_side != s.land_side || et.contacts != e.contacts) && watchdog_budget > 0;
      if (f <= (1 - options.armijo * a) * f0 || (set_changed && f < options.watchdog_growth * f0)) {
        if (set_changed && f > f0) {
          --watchdog_budget;
          ++summary.watchdog_steps;
        }
        decreased = true;
        break;
      }
      ++summary.line_search_backtracks;
    }
    if (!decreased) {
      // Newton's direction does not descend (a nearly singular system, e.g. near a buckling
      // bifurcation of a section): Levenberg–Marquardt steps on the same residual instead.
      decreased = levenberg_marquardt(sys, nq, b.reduced, options.max_step, options.levenberg_marquardt_tries,
                                      [&](const VectorX& step) { return try_step(step, 1.0) < f0; });
      summary.levenberg_marquardt_steps += decreased;
      if (!decreased) {
        if (stall(singular ? fmt::format("the Newton system is singular at residual {:.3e} N·m ({} free coordinates, "
                                         "{} wall contacts) and no least-squares step reduces it",
                                         residual_of(sys), sys.free_coordinates.size(), sys.contacts)
                           : fmt::format("stalled at {}: no step reduces it (a local minimum of the "
                                         "residual, not an equilibrium)", residual_text(sys))))
          break;
        continue;
      }
    }
    merit_history.push_back(merit(st));
    const size_t window = static_cast<size_t>(options.stall_window);
    const bool stagnant = merit_history.size() > window &&
                          merit_history.back() > options.stall_ratio * merit_history[merit_history.size() - 1 - window];
    accept();
    if (stagnant && stall(fmt::format("stalled at {}: {} iterations reduced it by less than {:.2g} %",
                                      residual_text(sys), options.stall_window, 100 * (1 - options.stall_ratio))))
      break;
  }

  // Results (e and sys belong to s).
  result.iterations = iteration;
  summary.newton_steps = iteration - summary.pseudo_time_steps;
  result.summary = std::move(summary);
  result.residual = residual_of(sys);
  result.joint_angles = s.q;
  result.tensions = e.tensions;
  result.length_changes = e.terms.delta_L;
  result.stretches = e.tensions.cwiseProduct(e.compliance);
  result.displacements = result.stretches - e.terms.delta_L;
  result.contact_moments = VectorX::Zero(nq);
  result.at_limit.assign(nq, false);
  if (!s.land_side.empty()) {
    result.on_land.assign(nq, false);
    result.land_capacity = e.land_capacity;
  }
  for (int c = 0; c < nq; ++c) {
    if (s.limit[c] == Limit::Land) {  // held at 0 by the land's moment λ = −Q_c, |λ| ≤ C·w/2
      result.on_land[c] = true;
      result.contact_moments[c] = -e.Q[c];
      continue;
    }
    // On a limit to rounding: a coordinate held there by a section sum lands within an ulp of it.
    const auto& j = model.joints()[joint_of[c]];
    constexpr double kOnLimit = 1e-12;
    const double upper = j.upper_of(c - j.coordinate), lower = j.lower_of(c - j.coordinate);
    if (s.q[c] < upper - kOnLimit && s.q[c] > lower + kOnLimit) continue;
    result.joint_angles[c] = s.q[c] >= upper - kOnLimit ? upper : lower;
    result.at_limit[c] = true;
    result.contact_moments[c] = -e.Q[c];
  }
  result.X_WT = e.terms.kinematics.X_WT;
  for (const auto& contact : e.terms.wall_contacts) result.wall_forces.push_back({contact.disk, contact.force});
  result.wall_multipliers = s.lambda;
  for (int i = 0; i < e.gaps.size(); ++i) {
    const WallCandidate c = wall_candidate(model, i);
    if (e.gaps[i] < result.min_wall_gap) {
      result.min_wall_gap = e.gaps[i];
      result.min_wall_gap_disk = c.disk;
      result.min_wall_gap_wall = c.wall;
    }
  }
  VectorX contact_gradient(nq);
  for (size_t a = 0; a < e.contacts.size(); ++a) {
    const int i = e.contacts[a];
    const WallCandidate c = wall_candidate(model, i);
    Vector6 W;
    wall_gap_gradient(model, p.load, e.terms, i, contact_gradient, &W);
    const Vector3 force_W = wall_contact_force(p.load.walls[c.wall], W, s.lambda[i]);
    result.wall_contacts.push_back({c.wall, p.load.walls[c.wall].name, c.disk, s.lambda[i], e.gaps[i], force_W});
    result.wall_forces.push_back({c.disk, force_W});
  }
  for (int k = 0; k < m; ++k)
    if (e.slack[k]) result.slack_cables.push_back(model.cables()[k].name);
  if (p.mode == Mode::Hold) finish_hold(p, e, result);

  if (!converged) {
    result.status = failure.empty() ? Status::MaxIterations : failure_status;
    result.message = failure.empty() ? fmt::format("no equilibrium within {} iterations", options.max_iterations) : failure;
    if (!past_limit.empty() && result.message.find("beyond its interlock") == std::string::npos)
      result.message = past_limit + "; the steps after it: " + result.message;
    return result;
  }
  result.status = Status::Converged;
  if (options.stability != StabilityCheck::None) linearize(s, e, sys);
  if (options.sum_sensitivity && p.mode == Mode::Inverse) {
    linearize(s, e, sys);
    result.sum_sensitivity = sum_sensitivity(sys, nq, static_cast<int>(p.rows.size()), b.reduced);
  }
  if (p.mode == Mode::Tension || p.mode == Mode::Hold) {
    // A hold's ∂Q/∂q has the cables' stiffness in it already (the tensions eliminated).
    check_stability(options, s, e.dQ_dq, p.mode == Mode::Hold ? "hold" : "tension", result);
  } else if (options.stability != StabilityCheck::None) {
    check_stability(options, s, displacement_control_jacobian(p, e), "displacement", result);
  } else {
    result.control_mode = "displacement";
  }
  // Loads against the cables' ratings.
  std::vector<std::string> over;
  for (int k = 0; k < m; ++k) {
    const auto& c = model.cables()[k];
    if (e.tensions[k] > c.rated_load)
      over.push_back(fmt::format("{} (section {}) needs {:.1f} N, rated {:.1f} N", c.name, c.section + 1, e.tensions[k], c.rated_load));
  }
  if (!over.empty()) {
    result.status = p.mode == Mode::Inverse ? Status::Infeasible : Status::RatedLoadExceeded;
    result.message = "beyond the rated load: " + cable_list(over);
  }
  if ((p.mode == Mode::Displacement || p.mode == Mode::Hold) && !result.slack_cables.empty())
    result.message += (result.message.empty() ? "" : "; ") + std::string("slack: ") + cable_list(result.slack_cables);
  for (int sec = 0; sec < model.section_count(); ++sec) {
    if (!frozen[sec]) continue;
    int low = -1;
    for (int k : p.section_cables[sec])
      if (s.driver[k] && s.tensions[k] < model.cables()[k].pretension && (low < 0 || s.tensions[k] < s.tensions[low])) low = k;
    if (low < 0) continue;
    const auto& c = model.cables()[low];
    result.message += (result.message.empty() ? "" : "; ") +
                      fmt::format("cable {} (section {}) at {:.2f} N, {:.2f} N below its pretension {:.1f} N: no choice "
                                  "of spare cables holds every cable at its pretension",
                                  c.name, sec + 1, s.tensions[low], c.pretension - s.tensions[low], c.pretension);
  }
  return result;
}

std::vector<Limit> limits_at(const model::RobotModel& model, const VectorX& q) {
  std::vector<Limit> limit(model.coordinate_count(), Limit::Free);
  for (const auto& j : model.joints())
    for (int k = 0; k < j.dof; ++k) {
      const double v = q[j.coordinate + k];
      if (v >= j.upper_of(k)) limit[j.coordinate + k] = Limit::Upper;
      if (v <= j.lower_of(k)) limit[j.coordinate + k] = Limit::Lower;
      if (j.has_land() && v == 0.0) limit[j.coordinate + k] = Limit::Land;
    }
  return limit;
}

void check_start(const model::RobotModel& model, const VectorX& q_start) {
  if (q_start.size() != model.coordinate_count())
    throw InvalidArgument(fmt::format("start has {} joint coordinates, the robot has {}", q_start.size(), model.coordinate_count()));
  kinematics::check_joint_limits(model, q_start);
}

}  // namespace detail
}  // namespace slender::statics
