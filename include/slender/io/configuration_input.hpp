#pragma once
/// Configuration input, as the CLI and files give it (degrees), turned into joint coordinates.
///   sections: "90,-5.6,...,30:45,..." — one angle per 1-DoF section, bend:direction per 2-DoF
///   joints:   "1.2,0.5,..." — every joint coordinate
///   file:     YAML or JSON with `sections_deg: [90, -5.6, ..., [30, 45], ...]` or `joints_deg: [...]`
#include <string>
#include <vector>

#include "slender/core/types.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::io {

/// Splits "a,b,c" into numbers. @throws InvalidArgument naming `what` and the bad item.
std::vector<double> parse_number_list(const std::string& text, const std::string& what);

/// Parses a --sections-deg list. @throws InvalidArgument for a wrong count or a bad item.
kinematics::SectionConfiguration parse_sections_deg(const model::RobotModel& model, const std::string& text,
                                                    const std::string& what = "--sections-deg");

/// Parses a --joints-deg list into q [rad]. @throws InvalidArgument.
VectorX parse_joints_deg(const model::RobotModel& model, const std::string& text,
                         const std::string& what = "--joints-deg");

/// Reads a configuration file into q [rad] (even split for sections_deg).
/// @throws ParseError naming file, line and key.
VectorX load_configuration_file(const model::RobotModel& model, const std::string& path);

}  // namespace slender::io
