#include "slender/calibration/requirements.hpp"

#include <algorithm>

#include "slender/core/error.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/statics/solvers.hpp"

namespace slender::calibration {

namespace {

// A length at its bound passes: the robot file's decimals and their sums are not exact.
constexpr double kLengthSlack = 1e-12;

void check_payload(const model::RobotModel& model, const Requirements& q, RequirementsCheck& c) {
  // A robot that cannot make the shape does not hold the tool in it.
  if (auto error = kinematics::cc_configuration_error(model, q.cc_radius)) {
    c.shape_error = *error;
    return;
  }
  const kinematics::SectionConfiguration cc = kinematics::cc_configuration(model, q.cc_radius);
  statics::Load load;
  load.payload_mass = q.payload_mass;
  statics::Options options;
  options.stability = statics::StabilityCheck::None;
  c.payload = statics::solve_inverse(model, cc, load,
                                     statics::uniform_directions(model, statics::FrictionDirection::Pulling), options);
  if (!c.payload.is_converged()) return;
  c.worst_cable = 0;
  const auto& T = c.payload.tensions;
  for (int k = 0; k < model.cable_count(); ++k)
    if (T[k] / model.cables()[k].rated_load > T[c.worst_cable] / model.cables()[c.worst_cable].rated_load)
      c.worst_cable = k;
  c.payload_passes = c.payload.status == statics::Status::Converged;
  // The slack margin: the same shape set unloaded, then the tool hung on it with the motors held.
  const auto pulling = statics::uniform_directions(model, statics::FrictionDirection::Pulling);
  const auto unloaded = statics::solve_inverse(model, cc, statics::Load{}, pulling, options);
  if (!unloaded.is_converged()) {
    c.slack.message = "the unloaded C-c inverse: " + unloaded.brief_report();
    return;
  }
  const auto held = statics::solve_forward_displacement(model, unloaded.displacements, load, pulling, unloaded, options);
  if (!held.is_converged()) {
    c.slack.message = "the tool hung with the motors held: " + held.brief_report();
    return;
  }
  c.slack.solved = true;
  int least = 0;
  for (int k = 1; k < model.cable_count(); ++k)
    if (held.tensions[k] < held.tensions[least]) least = k;
  c.slack.least_tension = held.tensions[least];
  c.slack.least_cable = model.cables()[least].name;
  c.slack.slack_cables = held.slack_cables;
  const auto taut = statics::solve_forward_taut(model, unloaded.displacements, load, pulling, unloaded,
                                                statics::kDefaultTensionFloor, options, &c.slack.floored_cables);
  c.slack.taut_solved = taut.is_converged();
  if (c.slack.taut_solved) c.slack.taut_slack_cables = taut.slack_cables;
}

}  // namespace

RequirementsCheck check_requirements(const model::RobotModel& model, const Requirements& q) {
  RequirementsCheck c;
  c.length = model.total_length();
  c.diameter = model.outer_diameter();
  c.sections = model.section_count();
  c.inner_to_outer = 1e9;
  for (const auto& s : model.sections()) {
    c.longest_section = std::max(c.longest_section, s.length);
    c.inner_to_outer = std::min(c.inner_to_outer, s.disk.inner_diameter / s.disk.outer_diameter);
  }
  c.length_passes = c.length >= q.min_length - kLengthSlack;
  c.diameter_passes = c.diameter <= q.max_diameter + kLengthSlack;
  c.section_length_passes = c.longest_section < q.max_section_length;
  c.sections_pass = c.sections >= q.min_sections;
  c.ratio_passes = c.diameter / c.length < q.max_diameter_to_length;
  c.inner_to_outer_passes = c.inner_to_outer > q.min_inner_to_outer;
  check_payload(model, q, c);
  return c;
}

}  // namespace slender::calibration
