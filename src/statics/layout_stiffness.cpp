#include "slender/statics/layout_stiffness.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "slender/statics/generalized_forces.hpp"

namespace slender::statics {

const char* to_string(BendingAxis axis) { return axis == BendingAxis::X ? "x" : "y"; }

namespace {

// Which axis coordinate k of joint j bends about, or false for a twist.
bool axis_of(const model::Joint& j, int k, BendingAxis& axis) {
  switch (j.coordinate_kind(k)) {
    case model::CoordinateKind::Bend: axis = j.axis == model::JointAxis::Y ? BendingAxis::Y : BendingAxis::X; return true;
    case model::CoordinateKind::BendX: axis = BendingAxis::Y; return true;  // β_x bends towards +x: about y
    case model::CoordinateKind::BendY: axis = BendingAxis::X; return true;
    case model::CoordinateKind::Twist: return false;
  }
  return false;
}

// Levers below this are a cable on the pivot line (or one that does not cross) [m].
constexpr double kNoLever = 1e-12;

}  // namespace

LayoutStiffness layout_stiffness(const model::RobotModel& model) {
  // The straight arm, no load, no friction: J_L is −d per gap and the compliance the cable's
  // whole length over EA, as the statics have them.
  ConfigurationTerms terms;
  const VectorX q = VectorX::Zero(model.coordinate_count());
  evaluate_terms(model, q, Load{}, direction_mask({FrictionDirection::None}), false, terms);
  std::vector<double> stiffness(model.cable_count());
  for (int k = 0; k < model.cable_count(); ++k)
    stiffness[k] = 1.0 / stretch_compliance(model, terms, k, FrictionDirection::None);

  LayoutStiffness out;
  for (int s = 0; s < model.section_count(); ++s) {
    const model::Section& section = model.sections()[s];
    for (const BendingAxis axis : {BendingAxis::X, BendingAxis::Y}) {
      std::vector<int> coordinates;
      for (int j = section.first_joint; j < section.first_joint + section.joint_count; ++j) {
        const model::Joint& joint = model.joints()[j];
        for (int c = 0; c < joint.dof; ++c) {
          BendingAxis a{};
          if (axis_of(joint, c, a) && a == axis) coordinates.push_back(joint.coordinate + c);
        }
      }
      if (coordinates.empty()) continue;
      AxisHold hold;
      hold.section = s;
      hold.axis = axis;
      hold.joint_count = static_cast<int>(coordinates.size());
      double min_lever = std::numeric_limits<double>::infinity();
      for (int k = 0; k < model.cable_count(); ++k) {
        double sum = 0.0;
        for (const int c : coordinates) sum += terms.J_L(k, c);
        const double d = -sum / static_cast<double>(coordinates.size());
        if (std::abs(d) < kNoLever) continue;
        const bool own = model.cables()[k].section == s;
        const double K = stiffness[k] * d * d;
        // A bend towards + lengthens the cables with d < 0: they hold it.
        (d < 0 ? hold.crossing_positive : hold.crossing_negative) += K;
        if (own) {
          (d < 0 ? hold.own_positive : hold.own_negative) += K;
          min_lever = std::min(min_lever, std::abs(d));
        }
        hold.levers.push_back({k, own, d, stiffness[k]});
      }
      hold.min_own_lever = std::isfinite(min_lever) ? min_lever : 0.0;
      out.axes.push_back(std::move(hold));
    }
  }
  double weakest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(out.axes.size()); ++i) {
    const AxisHold& h = out.axes[i];
    for (const bool positive : {true, false}) {
      const double K = positive ? h.own_positive : h.own_negative;
      if (K < weakest) {
        weakest = K;
        out.weakest = i;
        out.weakest_positive = positive;
      }
    }
  }
  return out;
}

}  // namespace slender::statics
