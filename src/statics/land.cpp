// The pivot land (model-notes §7's hypothesis; docs/statics.md, "The pivot land"): a pivot joint
// whose ridge has a flat land of width w rests on it at θ = 0 while the moment the rest of the
// model puts on it stays within C·w/2, C the compressive force of the cables crossing it; beyond,
// it rocks about the land's edge, which lengthens every cable crossing it by (w/2)·|θ|: the land
// resists with C·w/2, and under displacement control the cables stretch by it. In the engine's
// active set this is the soft threshold θ = S(θ + Q/κ, C·w/(2κ)) beside the interlocks
// (newton_system.cpp).
#include <algorithm>
#include <cmath>

#include "statics/detail/engine.hpp"

namespace slender::statics::detail {

namespace {

int direction_index(FrictionDirection d) { return static_cast<int>(d); }

// A cable cannot push the disks apart: only a non-converged iterate of a displacement solve has
// T < 0, and there it presses nothing.
double pressing(double tension) { return std::max(tension, 0.0); }

}  // namespace

bool has_land(const model::RobotModel& model) {
  return std::any_of(model.joints().begin(), model.joints().end(), [](const model::Joint& j) { return j.has_land(); });
}

double held_value(const model::RobotModel& model, const std::vector<int>& joint_of, int c, Limit limit) {
  if (limit == Limit::Land) return 0.0;
  return limit == Limit::Upper ? upper_of(model, joint_of, c) : lower_of(model, joint_of, c);
}

void evaluate_land(const Problem& p, Evaluation& e) {
  const auto& model = p.model;
  if (!has_land(model)) {
    e.land_capacity.resize(0);
    return;
  }
  e.land_capacity.setZero(model.coordinate_count());
  for (int ji = 0; ji < model.joint_count(); ++ji) {
    const model::Joint& j = model.joints()[ji];
    if (!j.has_land()) continue;
    double C = 0.0;
    for (int k = 0; k < model.cable_count(); ++k)
      if (model.cables()[k].anchor_joint >= ji)
        C += pressing(e.tensions[k]) * e.terms.factor[direction_index(p.directions[k])][ji];
    e.land_capacity[j.coordinate] = 0.5 * j.land_width * C;
  }
}

void start_land_sides(const model::RobotModel& model, State& s, const VectorX& Q, const VectorX& land_capacity) {
  if (!has_land(model)) {
    s.land_side.clear();
    return;
  }
  s.land_side.assign(model.coordinate_count(), 0);
  for (const model::Joint& j : model.joints()) {
    if (!j.has_land()) continue;
    const int c = j.coordinate;
    // A start on its land that the new problem pushes beyond the capacity leaves it: the start's
    // row q = 0 would be met at once and the solve end there.
    if (s.limit[c] == Limit::Land && std::abs(Q[c]) > land_capacity[c]) s.limit[c] = Limit::Free;
    switch (s.limit[c]) {
      case Limit::Land: break;
      case Limit::Upper: s.land_side[c] = 1; break;
      case Limit::Lower: s.land_side[c] = -1; break;
      case Limit::Free: s.land_side[c] = (s.q[c] != 0.0 ? s.q[c] > 0 : Q[c] > 0) ? 1 : -1; break;
    }
  }
}

void apply_land(const Problem& p, const State& s, Evaluation& e) {
  if (s.land_side.empty()) return;
  const auto& model = p.model;
  for (int ji = 0; ji < model.joint_count(); ++ji) {
    const model::Joint& j = model.joints()[ji];
    const int c = j.coordinate;
    if (!j.has_land()) continue;
    // Off the land, the active set's side (each row smooth on a fixed active set). On it, θ's own:
    // a joint locked there after a partial step, θ not yet 0, still lengthens its cables by
    // (w/2)·|θ|, so that the other rows do not jump when it comes onto its land.
    const int side = s.limit[c] != Limit::Land ? s.land_side[c] : s.q[c] > 0 ? 1 : s.q[c] < 0 ? -1 : 0;
    if (side == 0) continue;
    const double lever = 0.5 * j.land_width * side;  // ∂(the lengthening)/∂θ [m/rad]
    for (int k = 0; k < model.cable_count(); ++k) {
      if (model.cables()[k].anchor_joint < ji) continue;
      e.terms.delta_L[k] += lever * s.q[c];
      e.terms.piece_lengths(k, ji) += lever * s.q[c];  // the piece is that much longer, and stretches so
      e.terms.J_L(k, c) += lever;
      // −T_{k,j}·∂L/∂θ of that lengthening: −s·C·w/2 over the cables, with the tensions as they
      // are (add_cable_forces' law, so that the Jacobian through J_L is this term's).
      e.Q[c] -= e.tensions[k] * e.terms.factor[direction_index(p.directions[k])][ji] * lever;
    }
  }
  for (int k = 0; k < model.cable_count(); ++k) e.compliance[k] = stretch_compliance(model, e.terms, k, p.directions[k]);
  if (p.mode == Mode::Displacement) evaluate_springs(p, e);
}

}  // namespace slender::statics::detail
