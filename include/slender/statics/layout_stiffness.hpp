#pragma once
/// The hole layout's figure of merit (model-notes §7): how stiffly the cables hold each section's
/// bend when the motors hold their displacements, Σ EA/ℓ·d² about the section's bending axis.
///
/// A section's bending axis is the pivot line of its joints. Every joint of a bevelled (body)
/// section pivots about its disk's x axis, so the section has one axis, x (it bends towards ±y).
/// A twin-pivot (tip) section alternates y- and x-joints: it has two, x (its x-joints, bending
/// towards ±y) and y (its y-joints, bending towards ±x), each reported on its own. A continuous
/// section's β_y coordinates count as axis x and its β_x as axis y; twist is not a bend.
///
/// The section's bend about an axis is Θ, shared evenly by the n joints of that axis (the
/// section's mode; how it is shared among them is the rods' business, model-notes §7). A cable
/// crossing them changes length by ΔL = −d·Θ, its lever d = −(1/n)·Σ ∂L/∂θ over those joints at
/// the straight arm: the hole's signed distance from the pivot line (+ on the side a positive
/// bend goes towards) for bevelled and twin-pivot joints. Its axial stiffness EA/ℓ is the inverse
/// of the statics' stretch compliance (ℓ from the motor to its anchor, the outside length
/// included; statics::stretch_compliance at the straight arm, no friction).
///
/// A cable only pulls: a bend towards + (Θ > 0) lengthens the cables with d < 0, which then hold
/// it, K₊ = Σ_{d<0} EA/ℓ·d²; a bend towards − is held by those with d > 0, K₋ = Σ_{d>0} EA/ℓ·d².
/// (While every cable stays taut both sides hold together, K₊ + K₋; once the shortened side goes
/// slack, one side alone does: that is the figure that matters, §7's slack antagonists.)
///
/// Two sets of cables: `own`, the cables anchored in the section, and `crossing`, every cable that
/// crosses it (its own and those of the sections beyond it). The cables of the sections beyond cross
/// the section and its distal neighbour at the same levers, so a bend of the section undone by the
/// opposite bend of its neighbour leaves their lengths unchanged: against that S-shaped mode only the
/// section's own cables hold it. `own` is the figure of merit; the weakest names it.
#include <vector>

#include "slender/model/robot_model.hpp"

namespace slender::statics {

/// The pivot line a section's bend is about, in the disk frame.
enum class BendingAxis {
  X,  ///< about x: bends towards ±y (body joints, twin-pivot x-joints, continuous β_y)
  Y,  ///< about y: bends towards ±x (twin-pivot y-joints, continuous β_x)
};
const char* to_string(BendingAxis axis);

/// One cable's hold on one section's axis.
struct CableLever {
  int cable = 0;             ///< index in model.cables()
  bool own = false;          ///< anchored in this section
  double lever = 0.0;        ///< d [m]: + holds the bend towards −, − holds the bend towards +
  double axial_stiffness = 0.0;  ///< EA/ℓ of the whole cable, motor to anchor [N/m]
};

/// The cables' bending stiffness of one section about one axis [N·m/rad].
struct AxisHold {
  int section = 0;           ///< 0-based
  BendingAxis axis = BendingAxis::X;
  int joint_count = 0;       ///< the joints bending about this axis
  double own_positive = 0.0;       ///< K₊ from its own cables: against a bend towards +y (axis x) or +x (axis y)
  double own_negative = 0.0;       ///< K₋ from its own cables
  double crossing_positive = 0.0;  ///< K₊ from every cable that crosses it
  double crossing_negative = 0.0;  ///< K₋ from every cable that crosses it
  double min_own_lever = 0.0;      ///< the smallest |d| of its own cables [m]; 0 without own cables
  std::vector<CableLever> levers;  ///< every cable that crosses it (d ≠ 0), from the base cable on
  double own_weakest() const { return own_positive < own_negative ? own_positive : own_negative; }
};

struct LayoutStiffness {
  std::vector<AxisHold> axes;  ///< per section from the base, axis x before y
  int weakest = -1;            ///< index in `axes` of the smallest own K (either direction); -1 if none
  bool weakest_positive = false;  ///< whether that smallest K is K₊
};

/// The figure of merit of the robot's hole layout, at the straight arm (it depends on the holes, the
/// cables' EA and lengths, nothing else).
LayoutStiffness layout_stiffness(const model::RobotModel& model);

}  // namespace slender::statics
