#include "slender/io/configuration_input.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "io/detail/yaml_reader.hpp"
#include "slender/core/error.hpp"
#include "slender/core/paper.hpp"
#include "slender/core/units.hpp"

namespace slender::io {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

double parse_number(const std::string& item, const std::string& what, size_t index) {
  const std::string t = trim(item);
  double v = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(v))
    throw InvalidArgument(fmt::format("{}: item {} '{}' is not a number", what, index + 1, t));
  return v;
}

// Every separator ends an item, so "a,,b" and "a," have an empty item that the caller refuses
// by its position, and an empty text is one empty item: never no item at all (an empty last
// section of --sections-deg once indexed past its parts).
std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out(1);
  for (const char c : text) {
    if (c == sep)
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

/// One section's bend [rad], checked against its DoF.
kinematics::SectionBend section_bend(const model::RobotModel& model, int s, double theta, double phi, bool has_phi,
                                     const std::string& what) {
  const model::Section& sec = model.sections()[s];
  if (sec.dof == 1 && has_phi)
    throw InvalidArgument(fmt::format("{}: section {} has 1 DoF: give one angle, not bend:direction", what, s + 1));
  if (sec.dof == 2 && !has_phi)
    throw InvalidArgument(fmt::format("{}: section {} has 2 DoF: give bend:direction in degrees (e.g. 30:45)", what, s + 1));
  return {theta, phi};
}

}  // namespace

std::vector<double> parse_number_list(const std::string& text, const std::string& what) {
  std::vector<double> out;
  const auto items = split(text, ',');
  for (size_t i = 0; i < items.size(); ++i) out.push_back(parse_number(items[i], what, i));
  if (out.empty()) throw InvalidArgument(fmt::format("{}: expected a comma-separated list of numbers", what));
  return out;
}

std::string stiffness_test_payloads_text() { return fmt::format("{}", fmt::join(paper::kStiffnessTestPayloadsG, ",")); }

std::vector<double> parse_payloads_g(const std::string& text, const std::string& what) {
  std::vector<double> masses;
  for (double g : parse_number_list(text, what)) {
    if (g < 0) throw InvalidArgument(fmt::format("{}: payload {} g is negative", what, g));
    masses.push_back(units::g_to_kg(g));
  }
  return masses;
}

kinematics::SectionConfiguration parse_sections_deg(const model::RobotModel& model, const std::string& text,
                                                    const std::string& what) {
  const auto items = split(text, ',');
  if (static_cast<int>(items.size()) != model.section_count())
    throw InvalidArgument(fmt::format("{}: expected {} values (one per section), got {}", what, model.section_count(),
                                      items.size()));
  kinematics::SectionConfiguration c(model.section_count());
  for (int s = 0; s < model.section_count(); ++s) {
    const auto parts = split(items[s], ':');
    if (parts.size() > 2) throw InvalidArgument(fmt::format("{}: item {} '{}' has more than one ':'", what, s + 1, items[s]));
    const double theta = parse_number(parts[0], what, s);
    const double phi = parts.size() == 2 ? parse_number(parts[1], what, s) : 0.0;
    c[s] = section_bend(model, s, units::deg_to_rad(theta), units::deg_to_rad(phi), parts.size() == 2, what);
  }
  return c;
}

std::string joint_count_message(const model::RobotModel& model, const std::string& what, std::size_t got) {
  // A robot of 1-DoF joints has one angle per joint; a continuous backbone's joint has more,
  // and the message says how many and in what order.
  if (!kinematics::has_multi_coordinate_joints(model))
    return fmt::format("{}: expected {} joint angles, got {}", what, model.coordinate_count(), got);
  return fmt::format("{}: expected {} joint coordinates for {} joints ({}), got {}", what, model.coordinate_count(),
                     model.joint_count(), kinematics::coordinate_layout(model), got);
}

VectorX parse_joints_deg(const model::RobotModel& model, const std::string& text, const std::string& what) {
  const auto values = parse_number_list(text, what);
  if (static_cast<int>(values.size()) != model.coordinate_count())
    throw InvalidArgument(joint_count_message(model, what, values.size()));
  VectorX q(model.coordinate_count());
  for (int i = 0; i < q.size(); ++i) q[i] = units::deg_to_rad(values[i]);
  kinematics::check_joint_limits(model, q);
  return q;
}

VectorX load_configuration_file(const model::RobotModel& model, const std::string& path) {
  using namespace detail;
  // A joint or section angle beyond a full turn is no configuration of a continuum arm.
  constexpr Range kAngle = Range::symmetric(2.0 * units::kPi);
  const Context c(path);
  const YAML::Node root = load_document(c, read_text_file(path, "configuration file"), "a configuration file");
  if (!root.IsDefined() || root.IsNull()) c.fail(1, "", "the file holds no configuration; give sections_deg or joints_deg");
  const MapView m(c, root, "", 1, {"sections_deg", "joints_deg"}, "a configuration file");
  m.check_unknown();
  const Entry* sections = m.find("sections_deg");
  const Entry* joints = m.find("joints_deg");
  if (sections && joints) c.fail(std::max(sections->line, joints->line), "", "give sections_deg or joints_deg, not both");
  if (sections) {
    const YAML::Node& list = require_list(c, *sections, "section angles");
    if (static_cast<int>(list.size()) != model.section_count())
      c.fail(sections->line, sections->path, fmt::format("expected a list of {} entries", model.section_count()));
    kinematics::SectionConfiguration q(model.section_count());
    for (int s = 0; s < model.section_count(); ++s) {
      const Entry item{"", list[s], line_of(list[s], sections->line), fmt::format("sections_deg[{}]", s)};
      try {
        if (item.value.IsSequence()) {
          if (item.value.size() != 2) c.fail(item.line, item.path, "expected [bend, direction]");
          const auto bend = read_numbers(c, item, 2, kDeg, kAngle);
          q[s] = section_bend(model, s, bend[0], bend[1], true, "sections_deg");
        } else {
          q[s] = section_bend(model, s, read_number(c, item, kDeg, kAngle), 0.0, false, "sections_deg");
        }
      } catch (const ParseError&) {
        throw;
      } catch (const InvalidArgument& e) {
        c.fail(item.line, item.path, e.what());
      }
    }
    try {
      return kinematics::joints_from_sections(model, q);
    } catch (const InvalidArgument& e) {
      c.fail(sections->line, sections->path, e.what());
    }
  }
  if (joints) {
    const YAML::Node& list = require_list(c, *joints, "joint angles");
    if (static_cast<int>(list.size()) != model.coordinate_count())
      c.fail(joints->line, joints->path,
             kinematics::has_multi_coordinate_joints(model)
                 ? fmt::format("expected a list of {} joint coordinates ({})", model.coordinate_count(),
                               kinematics::coordinate_layout(model))
                 : fmt::format("expected a list of {} angles", model.coordinate_count()));
    const auto values = read_numbers(c, *joints, list.size(), kDeg, kAngle);
    VectorX q = Eigen::Map<const VectorX>(values.data(), static_cast<Eigen::Index>(values.size()));
    try {
      kinematics::check_joint_limits(model, q);
    } catch (const InvalidArgument& e) {
      c.fail(joints->line, joints->path, e.what());
    }
    return q;
  }
  c.fail(1, "", "expected sections_deg or joints_deg");
}

std::pair<std::vector<calibration::FitParameter>, std::vector<double>> parse_parameter_scales(const std::string& text,
                                                                                              const std::string& what) {
  std::vector<calibration::FitParameter> parameters;
  std::vector<double> scales;
  if (text.empty()) return {parameters, scales};
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw InvalidArgument(fmt::format("{}: '{}' is not NAME=SCALE (e.g. cable_EA=0.8)", what, item));
    const auto p = calibration::parse_fit_parameters(item.substr(0, eq));
    double scale = 0;
    try {
      size_t used = 0;
      scale = std::stod(item.substr(eq + 1), &used);
      if (used != item.size() - eq - 1) throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
      throw InvalidArgument(fmt::format("{}: '{}' is not a number in '{}'", what, item.substr(eq + 1), item));
    }
    if (!(scale > 0) || !std::isfinite(scale))
      throw InvalidArgument(fmt::format("{}: the scale of {} must be positive, got {}", what, item.substr(0, eq), scale));
    if (std::find(parameters.begin(), parameters.end(), p.front()) != parameters.end())
      throw InvalidArgument(fmt::format("{}: {} is given twice", what, item.substr(0, eq)));
    parameters.push_back(p.front());
    scales.push_back(scale);
  }
  return {parameters, scales};
}

}  // namespace slender::io
