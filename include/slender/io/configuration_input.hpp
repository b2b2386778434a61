#pragma once
/// Configuration input, as the CLI and files give it (degrees), turned into joint coordinates.
///   sections: "90,-5.6,...,30:45,..." — one angle per 1-DoF section, bend:direction per 2-DoF
///   joints:   "1.2,0.5,..." — every joint coordinate
///   file:     YAML or JSON with `sections_deg: [90, -5.6, ..., [30, 45], ...]` or `joints_deg: [...]`
#include <string>
#include <utility>
#include <vector>

#include "slender/calibration/parameter_fit.hpp"
#include "slender/core/types.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::io {

/// Splits "a,b,c" into numbers. @throws InvalidArgument naming `what` and the bad item.
std::vector<double> parse_number_list(const std::string& text, const std::string& what);

/// The paper's test-iv payloads as a list of grams: "0,45.4,90.8,136.2" (paper::kStiffnessTestPayloadsG).
std::string stiffness_test_payloads_text();
/// A list of payloads in grams ("0,45.4,90.8") as masses [kg].
/// @throws InvalidArgument naming `what` for a malformed list or a negative payload.
std::vector<double> parse_payloads_g(const std::string& text, const std::string& what = "--payloads-g");

/// Parses scales on fit parameters, "cable_EA=0.8,mu=1.3" (names as calibration::parse_fit_parameters
/// takes them): the parameters and their scales, in the order given; empty text, none.
/// @throws InvalidArgument naming `what` for an item that is not NAME=SCALE, an unknown or
/// repeated name, or a scale that is not a positive finite number.
std::pair<std::vector<calibration::FitParameter>, std::vector<double>> parse_parameter_scales(const std::string& text,
                                                                                              const std::string& what);

/// Parses a --sections-deg list. @throws InvalidArgument for a wrong count or a bad item.
kinematics::SectionConfiguration parse_sections_deg(const model::RobotModel& model, const std::string& text,
                                                    const std::string& what = "--sections-deg");

/// "what: expected N joint angles, got M", or for a robot with continuous joints "expected N joint
/// coordinates for J joints (3 per continuous joint: bend_x, bend_y, twist), got M".
std::string joint_count_message(const model::RobotModel& model, const std::string& what, std::size_t got);

/// Parses a --joints-deg list into q [rad]. @throws InvalidArgument.
VectorX parse_joints_deg(const model::RobotModel& model, const std::string& text,
                         const std::string& what = "--joints-deg");

/// Reads a configuration file into q [rad] (even split for sections_deg).
/// @throws ParseError naming file, line and key.
VectorX load_configuration_file(const model::RobotModel& model, const std::string& path);

}  // namespace slender::io
