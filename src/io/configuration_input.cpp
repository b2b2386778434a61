#include "slender/io/configuration_input.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "slender/core/error.hpp"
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

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, sep)) out.push_back(item);
  if (!text.empty() && text.back() == sep) out.emplace_back();
  return out;
}

kinematics::SectionBend section_bend_deg(const model::RobotModel& model, int s, double theta_deg, double phi_deg,
                                         bool has_phi, const std::string& what) {
  const model::Section& sec = model.sections()[s];
  if (sec.dof == 1 && has_phi)
    throw InvalidArgument(fmt::format("{}: section {} has 1 DoF: give one angle, not bend:direction", what, s + 1));
  if (sec.dof == 2 && !has_phi)
    throw InvalidArgument(fmt::format("{}: section {} has 2 DoF: give bend:direction in degrees (e.g. 30:45)", what, s + 1));
  return {units::deg_to_rad(theta_deg), units::deg_to_rad(phi_deg)};
}

}  // namespace

std::vector<double> parse_number_list(const std::string& text, const std::string& what) {
  std::vector<double> out;
  const auto items = split(text, ',');
  for (size_t i = 0; i < items.size(); ++i) out.push_back(parse_number(items[i], what, i));
  if (out.empty()) throw InvalidArgument(fmt::format("{}: expected a comma-separated list of numbers", what));
  return out;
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
    c[s] = section_bend_deg(model, s, theta, phi, parts.size() == 2, what);
  }
  return c;
}

VectorX parse_joints_deg(const model::RobotModel& model, const std::string& text, const std::string& what) {
  const auto values = parse_number_list(text, what);
  if (static_cast<int>(values.size()) != model.coordinate_count())
    throw InvalidArgument(fmt::format("{}: expected {} joint angles, got {}", what, model.coordinate_count(), values.size()));
  VectorX q(model.coordinate_count());
  for (int i = 0; i < q.size(); ++i) q[i] = units::deg_to_rad(values[i]);
  kinematics::check_joint_limits(model, q);
  return q;
}

VectorX load_configuration_file(const model::RobotModel& model, const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, 0, "", "cannot open the configuration file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ParseError(path, e.mark.line + 1, "", e.msg);
  }
  auto line_of = [](const YAML::Node& n) { return n.Mark().line + 1; };
  if (!root.IsMap()) throw ParseError(path, line_of(root), "", "expected a map with sections_deg or joints_deg");
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key != "sections_deg" && key != "joints_deg")
      throw ParseError(path, line_of(kv.first), key, "unknown key; expected sections_deg or joints_deg");
  }
  if (root["sections_deg"] && root["joints_deg"])
    throw ParseError(path, line_of(root), "", "give sections_deg or joints_deg, not both");
  auto number = [&](const YAML::Node& n, const std::string& key) {
    try {
      const double v = n.as<double>();
      if (!std::isfinite(v)) throw YAML::Exception(n.Mark(), "");
      return v;
    } catch (const YAML::Exception&) {
      throw ParseError(path, line_of(n), key, "expected a number");
    }
  };
  if (const YAML::Node list = root["sections_deg"]) {
    if (!list.IsSequence() || static_cast<int>(list.size()) != model.section_count())
      throw ParseError(path, line_of(list), "sections_deg", fmt::format("expected a list of {} entries", model.section_count()));
    kinematics::SectionConfiguration c(model.section_count());
    for (int s = 0; s < model.section_count(); ++s) {
      const YAML::Node item = list[s];
      const std::string key = fmt::format("sections_deg[{}]", s);
      try {
        if (item.IsSequence()) {
          if (item.size() != 2) throw ParseError(path, line_of(item), key, "expected [bend, direction]");
          c[s] = section_bend_deg(model, s, number(item[0], key), number(item[1], key), true, "sections_deg");
        } else {
          c[s] = section_bend_deg(model, s, number(item, key), 0.0, false, "sections_deg");
        }
      } catch (const ParseError&) {
        throw;
      } catch (const InvalidArgument& e) {
        throw ParseError(path, line_of(item), key, e.what());
      }
    }
    try {
      return kinematics::joints_from_sections(model, c);
    } catch (const InvalidArgument& e) {
      throw ParseError(path, line_of(list), "sections_deg", e.what());
    }
  }
  if (const YAML::Node list = root["joints_deg"]) {
    if (!list.IsSequence() || static_cast<int>(list.size()) != model.coordinate_count())
      throw ParseError(path, line_of(list), "joints_deg", fmt::format("expected a list of {} angles", model.coordinate_count()));
    VectorX q(model.coordinate_count());
    for (int i = 0; i < q.size(); ++i) q[i] = units::deg_to_rad(number(list[i], fmt::format("joints_deg[{}]", i)));
    try {
      kinematics::check_joint_limits(model, q);
    } catch (const InvalidArgument& e) {
      throw ParseError(path, line_of(list), "joints_deg", e.what());
    }
    return q;
  }
  throw ParseError(path, line_of(root), "", "expected sections_deg or joints_deg");
}

}  // namespace slender::io
