#include "slender/statics/reversal.hpp"

#include <cmath>

#include <fmt/format.h>

#include "slender/kinematics/forward_kinematics.hpp"
#include "slender/core/error.hpp"
#include "slender/statics/generalized_forces.hpp"
#include "slender/statics/solvers.hpp"
#include "slender/statics/stick_slip.hpp"

namespace slender::statics {

FrictionDirection reversed(FrictionDirection d) {
  switch (d) {
    case FrictionDirection::Pulling: return FrictionDirection::Releasing;
    case FrictionDirection::Releasing: return FrictionDirection::Pulling;
    case FrictionDirection::None: return FrictionDirection::None;
  }
  return d;
}

double reversal_travel(const model::RobotModel& model, const VectorX& q, const VectorX& tensions, int cable,
                       FrictionDirection from) {
  if (cable < 0 || cable >= model.cable_count())
    throw InvalidArgument(fmt::format("reversal travel: cable {} is not the robot's (0…{})", cable, model.cable_count() - 1));
  if (q.size() != model.coordinate_count() || tensions.size() != model.cable_count())
    throw InvalidArgument("reversal travel: joint angles or tensions do not fit the robot");
  if (from == FrictionDirection::None) return 0.0;
  const FrictionDirection to = reversed(from);
  ConfigurationTerms terms;
  evaluate_terms(model, q, Load{}, DirectionMask{true, true, false}, false, terms);
  const int anchor = model.cables()[cable].anchor_joint;
  const double T = tensions[cable];
  const double T_new = T * terms.factor[static_cast<int>(from)][anchor] / terms.factor[static_cast<int>(to)][anchor];
  return std::abs(T * stretch_compliance(model, terms, cable, from) - T_new * stretch_compliance(model, terms, cable, to));
}

namespace {

/// How far the arm of `solved` is from the base's.
void compare(const model::RobotModel& model, const kinematics::KinematicsResult& base, const StaticsResult& solved,
             Reversal& r) {
  r.status = solved.status;
  r.message = solved.message;
  if (!r.is_converged()) return;
  kinematics::KinematicsResult kin;
  kinematics::forward(model, solved.joint_angles, kin);
  r.tool_displacement = (kin.X_WT.translation() - base.X_WT.translation()).norm();
  const Eigen::AngleAxisd turn(base.X_WT.linear().transpose() * kin.X_WT.linear());
  r.tool_rotation = std::abs(turn.angle());
  for (size_t i = 0; i < kin.X_WD.size(); ++i) {
    const double d = (kin.X_WD[i].translation() - base.X_WD[i].translation()).norm();
    if (d > r.largest_disk_displacement) {
      r.largest_disk_displacement = d;
      r.largest_disk = static_cast<int>(i);
    }
  }
}

// Cable k's motor turned back past its stick travel on the held arm, every hole sticking or
// slipping: how far the tool goes and how many of its holes give.
HeldTurn held_turn(const model::RobotModel& model, const StaticsResult& base, const Load& load,
                   const std::vector<FrictionDirection>& directions, int k, const Options& options,
                   Workspace& workspace) {
  HeldTurn h;
  h.computed = true;
  // Pulled in, the motor turns back by paying out (u falls); paid out, by pulling in.
  const double back = directions[k] == FrictionDirection::Pulling ? -1.0 : 1.0;
  h.travel = kHeldTurnFactor * reversal_travel(model, base.joint_angles, base.tensions, k, directions[k]);
  VectorX u = base.displacements;
  u[k] += back * h.travel;
  const StaticsResult turned = solve_hold(model, u, load, stick_all(model, directions), base, options, &workspace);
  h.status = turned.status;
  if (!turned.is_converged()) return h;
  h.tool_displacement = (turned.X_WT.translation() - base.X_WT.translation()).norm();
  // Paid out (back < 0), the cable slides back towards the anchor: s > 0.
  const VectorX& slips = turned.friction_state[k].slips;
  h.holes = static_cast<int>(slips.size());
  for (int i = 0; i < slips.size(); ++i) h.holes_reversed += -back * slips[i] > 0.0;
  return h;
}

}  // namespace

int ReversalReport::largest() const {
  int best = -1;
  for (size_t i = 0; i < cables.size(); ++i)
    if (cables[i].is_converged() && (best < 0 || cables[i].tool_displacement > cables[best].tool_displacement))
      best = static_cast<int>(i);
  return best;
}

ReversalReport friction_reversals(const model::RobotModel& model, const kinematics::SectionConfiguration& configuration,
                                  const Load& load, const std::vector<FrictionDirection>& directions,
                                  const Options& options, bool held) {
  ReversalReport report;
  Workspace workspace;
  report.base = solve_inverse(model, configuration, load, directions, options, nullptr, &workspace);
  if (!report.base.is_converged()) return report;
  kinematics::KinematicsResult base;
  kinematics::forward(model, report.base.joint_angles, base);
  for (int k = 0; k < model.cable_count(); ++k) {
    if (directions[k] == FrictionDirection::None) continue;
    std::vector<FrictionDirection> d = directions;
    d[k] = reversed(d[k]);
    const StaticsResult solved = solve_inverse(model, configuration, load, d, options, &report.base, &workspace);
    Reversal& r = report.cables.emplace_back();
    r.cable = k;
    r.tension_before = report.base.tensions[k];
    r.tension_after = solved.is_converged() ? solved.tensions[k] : 0.0;
    compare(model, base, solved, r);
    if (held) r.held = held_turn(model, report.base, load, directions, k, options, workspace);
  }
  std::vector<FrictionDirection> all = directions;
  for (auto& d : all) d = reversed(d);
  compare(model, base, solve_inverse(model, configuration, load, all, options, &report.base, &workspace), report.all);
  return report;
}

}  // namespace slender::statics
