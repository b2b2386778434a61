#pragma once
/// Command-line and file forms of the static solves' inputs.
#include <string>
#include <vector>

#include "slender/model/robot_model.hpp"
#include "slender/statics/solvers.hpp"
#include "slender/statics/statics_types.hpp"
#include "slender/statics/stick_slip.hpp"

namespace slender::io {

/// Parses --friction: "pull", "release" or "none" for every cable, or a list such as
/// "release,s1+=pull,s11c0=none" where a bare word sets the default (pull when absent) and
/// name=direction entries set single cables. @throws InvalidArgument naming the bad entry.
std::vector<statics::FrictionDirection> parse_friction_directions(const model::RobotModel& model, const std::string& text);

/// Parses --friction of a hold (`statics forward`): as parse_friction_directions(), and "stick" for
/// the per-hole stick–slip (stick_slip.hpp), e.g. "stick,s11c0=none"; a stick cable's direction is
/// Pulling (how a start without a friction state slid). @throws InvalidArgument naming the bad entry.
statics::HoldFriction parse_hold_friction(const model::RobotModel& model, const std::string& text);

/// Parses --hold: "displacement" or "tension" for every cable, or a list such as
/// "s1+=displacement,s3-=tension" where a bare word sets the default (`fallback` when absent).
/// @throws InvalidArgument naming the bad entry.
std::vector<statics::CableHold> parse_cable_holds(const model::RobotModel& model, const std::string& text,
                                                  statics::CableHold fallback);

/// "FX,FY,FZ" → vector. @throws InvalidArgument naming `what`.
Vector3 parse_vector3(const std::string& text, const std::string& what);

/// One value per cable, in the robot file's cable order, scaled by `scale` (e.g. 1e-3 for mm).
VectorX parse_cable_values(const model::RobotModel& model, const std::string& text, double scale, const std::string& what);

/// A mixed hold as `statics forward --hold` takes it: `holds` (not empty) as parse_cable_holds()
/// reads it, a cable it does not set on the kind of value given (displacement when
/// `displacements_mm` is given, else tension); the held values from `displacements_mm` [mm] and
/// `tensions_n` [N], one per cable (either may be empty).
/// @throws InvalidArgument naming the flag (--hold, --displacements-mm, --tensions-n) of a bad entry.
statics::MixedHold parse_mixed_hold(const model::RobotModel& model, const std::string& holds,
                                    const std::string& displacements_mm, const std::string& tensions_n);

}  // namespace slender::io
