#include "slender/control/arm_plant.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/statics/reversal.hpp"
#include "slender/statics/stick_slip.hpp"

namespace slender::control {

void PlantOptions::validate() const {
  if (!(reversal_threshold >= 0.0) || !std::isfinite(reversal_threshold))
    throw InvalidArgument(fmt::format("plant: reversal threshold must be ≥ 0 m, got {}", reversal_threshold));
  if (max_bisections < 0 || max_bisections > 12)
    throw InvalidArgument(fmt::format("plant: bisections must be 0…12, got {}", max_bisections));
  statics.validate();
}

ArmPlant::ArmPlant(const model::RobotModel& model, statics::StaticsResult start,
                   std::vector<statics::FrictionDirection> directions, PlantOptions options)
    : model_(model), state_(std::move(start)), directions_(std::move(directions)), options_(std::move(options)) {
  options_.validate();
  if (!state_.is_converged())
    throw InvalidArgument("plant: the start is not an equilibrium (" + state_.message + ")");
  if (state_.joint_angles.size() != model_.coordinate_count() || state_.displacements.size() != model_.cable_count() ||
      state_.tensions.size() != model_.cable_count())
    throw InvalidArgument("plant: the start does not fit the robot (joint angles, tensions or displacements)");
  if (static_cast<int>(directions_.size()) != model_.cable_count())
    throw InvalidArgument(fmt::format("plant: {} friction directions for {} cables", directions_.size(),
                                      model_.cable_count()));
  motors_ = state_.displacements;
  cables_.assign(model_.cable_count(), CableState{});
  for (int k = 0; k < model_.cable_count(); ++k) cables_[k].extreme = motors_[k];
  if (options_.stick_slip) {
    // The start slid as its directions say: each hole at its limit, the way its cable slid.
    state_.friction_state = statics::sliding_state(model_, state_, directions_);
    last_slip_.resize(model_.cable_count());
    for (int k = 0; k < model_.cable_count(); ++k) {
      const signed char way = directions_[k] == statics::FrictionDirection::Pulling     ? -1
                              : directions_[k] == statics::FrictionDirection::Releasing ? 1
                                                                                        : 0;
      last_slip_[k].assign(model_.cables()[k].pieces.size(), way);
    }
  }
}

int ArmPlant::stuck_cables() const {
  int n = 0;
  if (options_.stick_slip) {
    // Every hole of the cable held in the last move.
    for (const auto& cable : state_.friction_state) n += cable.slips.isZero(0.0);
    return n;
  }
  for (const CableState& c : cables_) n += c.stuck;
  return n;
}

namespace {

/// The load a fraction t of the way from a to b: a channel's entry and a wall move with the feed.
statics::Load between(const statics::Load& a, const statics::Load& b, double t) {
  statics::Load l = b;
  if (a.channels.size() == b.channels.size())
    for (size_t i = 0; i < l.channels.size(); ++i)
      l.channels[i].entry_W = a.channels[i].entry_W + t * (b.channels[i].entry_W - a.channels[i].entry_W);
  if (a.walls.size() == b.walls.size())
    for (size_t i = 0; i < l.walls.size(); ++i) {
      l.walls[i].point_W = a.walls[i].point_W + t * (b.walls[i].point_W - a.walls[i].point_W);
      l.walls[i].hole_point_W = a.walls[i].hole_point_W + t * (b.walls[i].hole_point_W - a.walls[i].hole_point_W);
    }
  return l;
}

}  // namespace

bool ArmPlant::settle(const statics::StaticsResult& from, const statics::Load& from_load, const VectorX& to,
                      const statics::Load& load, const std::vector<statics::FrictionDirection>& directions, int depth,
                      statics::StaticsResult& out) {
  ++solves_;
  if (options_.stick_slip) {
    out = statics::solve_hold(model_, to, load, statics::stick_all(model_, directions), from, options_.statics, &workspace_);
    // An equilibrium past the rated loads from one that was within them is no step of the arm's
    // (the hold's fallbacks can find a jammed one: every antagonist at kilonewtons, step 83 of the
    // 90 mm insertion); halves of the move instead.
    if (out.status == statics::Status::Converged ||
        (out.is_converged() && from.status == statics::Status::RatedLoadExceeded))
      return true;
    if (depth >= options_.max_bisections) return false;
    return settle_in_halves(from, from_load, to, load, directions, depth, out);
  }
  out = statics::solve_forward_displacement(model_, to, load, directions, from, options_.statics, &workspace_);
  if (out.is_converged()) return true;
  // Where a disk comes onto a wall the force has a kink at the contact's onset, and Newton from the
  // last equilibrium can stall on it although the equilibrium is there: start again from the
  // joint angles alone (the tensions from the stretch), then with short steps.
  ++solves_;
  out = statics::solve_forward_displacement(model_, to, load, directions, from.joint_angles, options_.statics, &workspace_);
  if (out.is_converged()) return true;
  ++solves_;
  statics::Options careful = options_.statics;
  careful.max_step = std::min(careful.max_step, 0.01);
  careful.max_iterations = std::max(careful.max_iterations, 1000);
  // The arm's holes can stick: where no sliding equilibrium is on the branch, the one they hold
  // short of sliding (statics::Options::accept_sticking).
  careful.accept_sticking = true;
  out = statics::solve_forward_displacement(model_, to, load, directions, from, careful, &workspace_);
  if (out.is_converged()) return true;
  if (depth >= options_.max_bisections) return false;
  return settle_in_halves(from, from_load, to, load, directions, depth, out);
}

bool ArmPlant::settle_in_halves(const statics::StaticsResult& from, const statics::Load& from_load, const VectorX& to,
                                const statics::Load& load, const std::vector<statics::FrictionDirection>& directions,
                                int depth, statics::StaticsResult& out) {
  // The arm moves continuously with its motors and the feed: reach the midpoint of both first (a
  // wall's mouth that moves with the feed can sweep over a disk), then go on from there.
  const VectorX mid = 0.5 * (from.displacements + to);
  const statics::Load mid_load = between(from_load, load, 0.5);
  statics::StaticsResult half;
  if (!settle(from, from_load, mid, mid_load, directions, depth + 1, half)) {
    out = std::move(half);
    return false;
  }
  return settle(half, mid_load, to, load, directions, depth + 1, out);
}

MoveStatus ArmPlant::move_to(const VectorX& displacements, const statics::Load& load) {
  if (displacements.size() != model_.cable_count())
    throw InvalidArgument(fmt::format("plant: {} displacements for {} cables", displacements.size(),
                                      model_.cable_count()));
  if (!displacements.allFinite()) throw InvalidArgument("plant: a displacement is not finite");
  if (options_.stick_slip) return move_holding(displacements, load);
  std::vector<statics::FrictionDirection> directions = directions_;
  std::vector<CableState> cables = cables_;
  VectorX seen = displacements;  // what the arm sees of each cable
  int flips = 0;
  for (int k = 0; k < model_.cable_count(); ++k) {
    if (directions[k] == statics::FrictionDirection::None) continue;
    CableState& c = cables[k];
    const double sign = directions[k] == statics::FrictionDirection::Pulling ? 1.0 : -1.0;
    if (!c.stuck) {
      if (sign * (displacements[k] - c.extreme) >= 0.0) {
        c.extreme = displacements[k];  // moving on the way it slides
        continue;
      }
      if (sign * (displacements[k] - c.extreme) >= -options_.reversal_threshold) continue;
      // The motor turns back: the cable sticks until the motor has taken up its stretch difference.
      c.stuck = true;
      c.turn_point = c.extreme;
      c.travel = statics::reversal_travel(model_, state_.joint_angles, state_.tensions, k, directions[k]);
    }
    const double back = sign * (c.turn_point - displacements[k]);  // travel back from the turn
    if (back <= 0.0) {
      c.stuck = false;  // returned past the turn point: slides on the old way
      c.extreme = displacements[k];
    } else if (back >= c.travel) {
      c.stuck = false;  // the stick phase is over: it slides the other way
      c.extreme = displacements[k];
      directions[k] = statics::reversed(directions[k]);
      ++flips;
    } else {
      seen[k] = c.turn_point;
    }
  }
  statics::StaticsResult next;
  if (!settle(state_, has_load_ ? last_load_ : load, seen, load, directions, 0, next)) {
    message_ = "the arm found no equilibrium at the commanded displacements: " + next.message;
    return MoveStatus::NoEquilibrium;
  }
  state_ = std::move(next);
  last_load_ = load;
  has_load_ = true;
  motors_ = displacements;
  cables_ = std::move(cables);
  directions_ = std::move(directions);
  reversals_ += flips;
  message_.clear();
  return MoveStatus::Settled;
}

MoveStatus ArmPlant::move_holding(const VectorX& displacements, const statics::Load& load) {
  statics::StaticsResult next;
  if (!settle(state_, has_load_ ? last_load_ : load, displacements, load, directions_, 0, next)) {
    message_ = "the arm found no equilibrium at the commanded displacements: " + next.message;
    return MoveStatus::NoEquilibrium;
  }
  // Friction events: holes that slip the other way from their last slip.
  for (int k = 0; k < model_.cable_count(); ++k) {
    const VectorX& slips = next.friction_state[k].slips;
    for (int i = 0; i < slips.size(); ++i) {
      const signed char way = slips[i] > 0 ? 1 : slips[i] < 0 ? -1 : 0;
      if (way == 0) continue;
      if (last_slip_[k][i] != 0 && way != last_slip_[k][i]) ++reversals_;
      last_slip_[k][i] = way;
    }
  }
  state_ = std::move(next);
  last_load_ = load;
  has_load_ = true;
  motors_ = displacements;
  message_.clear();
  return MoveStatus::Settled;
}

}  // namespace slender::control
