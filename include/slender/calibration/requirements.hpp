#pragma once
/// The design requirements of the paper's Section II, checked against a compiled robot: its
/// length, diameter and sections, and the tool held at the tip in the C-c shape (model-notes §5),
/// as mounted in the robot file, within every cable's rated load. `slender check` prints it.
#include <string>
#include <vector>

#include "slender/core/paper.hpp"
#include "slender/model/robot_model.hpp"
#include "slender/statics/statics_types.hpp"

namespace slender::calibration {

/// Sec. II's thresholds; the defaults are the paper's.
struct Requirements {
  double min_length = 0.700;              ///< the arm at least this long [m]
  double max_diameter = 0.015;            ///< its outer diameter at most [m]
  double max_section_length = 0.060;      ///< every section shorter than this [m]
  int min_sections = 11;                  ///< at least this many sections
  double max_diameter_to_length = 0.02;   ///< outer diameter / length below this
  double min_inner_to_outer = 0.5;        ///< every disk's inner / outer diameter above this
  double payload_mass = paper::kToolMass; ///< held at the tip in the C-c shape [kg]
  double cc_radius = paper::kCcRadius;    ///< that C-c shape's radius [m]
};

/// What the robot has, and whether each requirement holds.
struct RequirementsCheck {
  double length = 0;               ///< [m]
  double diameter = 0;             ///< [m]
  double longest_section = 0;      ///< [m]
  int sections = 0;
  double inner_to_outer = 0;       ///< the least over the sections
  /// The payload: why the C-c shape cannot be made (empty when it can); else the inverse statics
  /// there under the payload, friction pulling, and its most loaded cable relative to its rating.
  std::string shape_error;
  statics::StaticsResult payload;
  int worst_cable = -1;            ///< -1 when the statics did not converge
  /// The slack margin (issue 16, model-notes §7: the paper's motors keep every cable taut): the
  /// C-c shape set unloaded (the inverse, friction pulling), then the payload hung on the tool with
  /// the motors holding their displacements, as in test iv. The least tension there, its cable,
  /// and every cable slack. Reported, not a requirement: the default robot's antagonists go slack
  /// unless the motors keep them taut (test iv's default hold, statics::solve_forward_taut), which
  /// then holds them at their pretension (`floored_cables`).
  struct SlackMargin {
    bool solved = false;        ///< both solves converged (else `message` says which did not)
    std::string message;
    double least_tension = 0;   ///< [N]
    std::string least_cable;
    std::vector<std::string> slack_cables;
    bool taut_solved = false;   ///< the same with the motors' tension floor converged
    std::vector<std::string> floored_cables;  ///< held at their pretension by the floor
    std::vector<std::string> taut_slack_cables;  ///< slack even so (a floor of zero)
  } slack;
  bool length_passes = false, diameter_passes = false, section_length_passes = false, sections_pass = false,
       ratio_passes = false, inner_to_outer_passes = false, payload_passes = false;
  bool passed() const {
    return length_passes && diameter_passes && section_length_passes && sections_pass && ratio_passes &&
           inner_to_outer_passes && payload_passes;
  }
};

/// Checks `model` against `requirements`. A length equal to its bound passes (to 1e-12 m).
RequirementsCheck check_requirements(const model::RobotModel& model, const Requirements& requirements = {});

}  // namespace slender::calibration
