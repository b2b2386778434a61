#include "slender/io/scene_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/io/csv.hpp"
#include "slender/io/robot_file.hpp"

namespace slender::io {

namespace {

constexpr int kFormatVersion = 1;

int line_of(const YAML::Node& node, int fallback) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() || mark.line < 0 ? fallback : mark.line + 1;
}

/// Reads one YAML map with known keys; records every key's line for later messages.
class Reader {
 public:
  Reader(std::string file, std::map<std::string, int>& lines) : file_(std::move(file)), lines_(lines) {}
  [[noreturn]] void fail(int line, const std::string& key, const std::string& what) const {
    throw ParseError(file_, line, key, what);
  }
  /// Checks node is a map whose keys are all in `known`; returns key → (value, line).
  std::map<std::string, std::pair<YAML::Node, int>> map(const YAML::Node& node, const std::string& path, int line,
                                                        const std::vector<std::string>& known) const {
    if (!node.IsMap()) fail(line, path, "expected a map of keys");
    std::map<std::string, std::pair<YAML::Node, int>> out;
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      const int key_line = line_of(kv.first, line);
      const std::string full = path.empty() ? key : path + "." + key;
      if (std::find(known.begin(), known.end(), key) == known.end()) {
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        fail(key_line, full, fmt::format("unknown key '{}'; {} takes: {}", key, path.empty() ? "a scene" : path, list));
      }
      if (out.count(key)) fail(key_line, full, fmt::format("duplicate key; it is already given on line {}", out[key].second));
      out[key] = {kv.second, key_line};
      lines_[full] = key_line;
    }
    return out;
  }
  double number(const std::pair<YAML::Node, int>& v, const std::string& key, double scale, bool positive) const {
    if (!v.first.IsScalar()) fail(v.second, key, "expected a number");
    double x = 0;
    try {
      size_t used = 0;
      x = std::stod(v.first.Scalar(), &used);
      if (used != v.first.Scalar().size()) throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
      fail(v.second, key, fmt::format("expected a number, got '{}'", v.first.Scalar()));
    }
    if (!std::isfinite(x)) fail(v.second, key, "expected a finite number");
    if (positive && !(x > 0)) fail(v.second, key, fmt::format("must be greater than zero, got {}", v.first.Scalar()));
    return x * scale;
  }
  Vector3 vector3(const std::pair<YAML::Node, int>& v, const std::string& key, double scale) const {
    if (!v.first.IsSequence() || v.first.size() != 3) fail(v.second, key, "expected a list of 3 numbers like [0, 0, 1]");
    Vector3 out;
    for (int i = 0; i < 3; ++i) out[i] = number({v.first[i], v.second}, fmt::format("{}[{}]", key, i), scale, false);
    return out;
  }
  template <class M>
  const std::pair<YAML::Node, int>& require(const M& m, const std::string& key, const std::string& path, int line) const {
    const auto it = m.find(key);
    if (it == m.end()) fail(line, path.empty() ? key : path + "." + key, fmt::format("missing key '{}'", key));
    return it->second;
  }

 private:
  std::string file_;
  std::map<std::string, int>& lines_;
};

Matrix3 rotation_xyz(const Vector3& angles) {
  return (Eigen::AngleAxisd(angles.x(), Vector3::UnitX()) * Eigen::AngleAxisd(angles.y(), Vector3::UnitY()) *
          Eigen::AngleAxisd(angles.z(), Vector3::UnitZ()))
      .toRotationMatrix();
}

}  // namespace

planning::Scene parse_scene(const std::string& yaml_text, const std::string& file_name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ParseError(file_name, e.mark.line + 1, "", fmt::format("not valid YAML: {}", e.msg));
  }
  std::map<std::string, int> lines;
  const Reader r(file_name, lines);
  constexpr double mm = 1e-3;
  const auto top = r.map(root, "", 1, {"format_version", "name", "combustor", "port", "feed", "tool", "repair_patch", "c_path", "obstacles"});
  const auto& version = r.require(top, "format_version", "", 1);
  if (!version.first.IsScalar() || version.first.Scalar() != std::to_string(kFormatVersion))
    r.fail(version.second, "format_version", fmt::format("this build reads scene format {} only", kFormatVersion));
  planning::Scene s;
  if (const auto it = top.find("name"); it != top.end()) s.name = it->second.first.Scalar();

  const auto& cb = r.require(top, "combustor", "", 1);
  const auto c = r.map(cb.first, "combustor", cb.second,
                       {"engine_axis", "midline_radius_mm", "annulus_height_mm", "axial_depth_mm"});
  if (const auto it = c.find("engine_axis"); it != c.end()) {
    const auto ax = r.map(it->second.first, "combustor.engine_axis", it->second.second, {"point_mm", "direction"});
    if (ax.count("point_mm")) s.combustor.axis_point_W = r.vector3(ax.at("point_mm"), "combustor.engine_axis.point_mm", mm);
    if (ax.count("direction"))
      s.combustor.axis_direction_W = r.vector3(ax.at("direction"), "combustor.engine_axis.direction", 1.0);
  }
  s.combustor.midline_radius = r.number(r.require(c, "midline_radius_mm", "combustor", cb.second), "combustor.midline_radius_mm", mm, true);
  s.combustor.annulus_height = r.number(r.require(c, "annulus_height_mm", "combustor", cb.second), "combustor.annulus_height_mm", mm, true);
  s.combustor.axial_depth = r.number(r.require(c, "axial_depth_mm", "combustor", cb.second), "combustor.axial_depth_mm", mm, true);

  const auto& pt = r.require(top, "port", "", 1);
  const auto p = r.map(pt.first, "port", pt.second, {"entry_mm", "direction", "diameter_mm", "length_mm"});
  s.port.entry_W = r.vector3(r.require(p, "entry_mm", "port", pt.second), "port.entry_mm", mm);
  s.port.direction_W = r.vector3(r.require(p, "direction", "port", pt.second), "port.direction", 1.0);
  s.port.diameter = r.number(r.require(p, "diameter_mm", "port", pt.second), "port.diameter_mm", mm, true);
  s.port.length = r.number(r.require(p, "length_mm", "port", pt.second), "port.length_mm", mm, true);

  if (const auto it = top.find("feed"); it != top.end()) {
    const auto f = r.map(it->second.first, "feed", it->second.second, {"tube_diameter_mm", "travel_mm"});
    if (f.count("tube_diameter_mm")) s.feed.tube_diameter = r.number(f.at("tube_diameter_mm"), "feed.tube_diameter_mm", mm, true);
    if (f.count("travel_mm")) s.feed.travel = r.number(f.at("travel_mm"), "feed.travel_mm", mm, true);
  }
  if (const auto it = top.find("tool"); it != top.end()) {
    const auto t = r.map(it->second.first, "tool", it->second.second, {"nozzle_offset_mm", "stand_off_mm", "mass_g"});
    if (t.count("nozzle_offset_mm")) s.tool.nozzle_offset = r.number(t.at("nozzle_offset_mm"), "tool.nozzle_offset_mm", mm, true);
    if (t.count("stand_off_mm")) s.tool.stand_off = r.number(t.at("stand_off_mm"), "tool.stand_off_mm", mm, true);
    if (t.count("mass_g")) {
      s.tool.mass = r.number(t.at("mass_g"), "tool.mass_g", 1e-3, false);
      if (s.tool.mass < 0) r.fail(t.at("mass_g").second, "tool.mass_g", "must not be negative");
    }
  }
  if (const auto it = top.find("repair_patch"); it != top.end()) {
    const auto rp = r.map(it->second.first, "repair_patch", it->second.second, {"circumferential_offset_mm"});
    if (rp.count("circumferential_offset_mm"))
      s.repair_patch.circumferential_offset =
          r.number(rp.at("circumferential_offset_mm"), "repair_patch.circumferential_offset_mm", mm, false);
  }
  if (const auto it = top.find("c_path"); it != top.end()) {
    const auto cp = r.map(it->second.first, "c_path", it->second.second, {"offset_mm", "start_mm", "ramp_mm"});
    if (cp.count("offset_mm")) s.c_path.offset = r.number(cp.at("offset_mm"), "c_path.offset_mm", mm, false);
    if (cp.count("start_mm")) {
      s.c_path.start = r.number(cp.at("start_mm"), "c_path.start_mm", mm, false);
      if (s.c_path.start < 0) r.fail(cp.at("start_mm").second, "c_path.start_mm", "must not be negative");
    }
    if (cp.count("ramp_mm")) s.c_path.ramp = r.number(cp.at("ramp_mm"), "c_path.ramp_mm", mm, true);
  }
  if (const auto it = top.find("obstacles"); it != top.end()) {
    if (!it->second.first.IsSequence()) r.fail(it->second.second, "obstacles", "expected a list of obstacles");
    for (size_t i = 0; i < it->second.first.size(); ++i) {
      const YAML::Node node = it->second.first[i];
      const std::string path = fmt::format("obstacles[{}]", i);
      const int line = line_of(node, it->second.second);
      const auto o = r.map(node, path, line, {"name", "cylinder", "plane", "box"});
      planning::Obstacle ob;
      ob.name = o.count("name") ? o.at("name").first.Scalar() : fmt::format("obstacle {}", i + 1);
      const int kinds = static_cast<int>(o.count("cylinder") + o.count("plane") + o.count("box"));
      if (kinds != 1) r.fail(line, path, "an obstacle needs exactly one of cylinder, plane or box");
      if (o.count("cylinder")) {
        const auto& v = o.at("cylinder");
        const auto m = r.map(v.first, path + ".cylinder", v.second, {"from_mm", "to_mm", "radius_mm"});
        ob.kind = planning::ObstacleKind::Cylinder;
        ob.point_W = r.vector3(r.require(m, "from_mm", path + ".cylinder", v.second), path + ".cylinder.from_mm", mm);
        ob.point2_W = r.vector3(r.require(m, "to_mm", path + ".cylinder", v.second), path + ".cylinder.to_mm", mm);
        ob.radius = r.number(r.require(m, "radius_mm", path + ".cylinder", v.second), path + ".cylinder.radius_mm", mm, true);
      } else if (o.count("plane")) {
        const auto& v = o.at("plane");
        const auto m = r.map(v.first, path + ".plane", v.second, {"point_mm", "normal"});
        ob.kind = planning::ObstacleKind::Plane;
        ob.point_W = r.vector3(r.require(m, "point_mm", path + ".plane", v.second), path + ".plane.point_mm", mm);
        ob.normal_W = r.vector3(r.require(m, "normal", path + ".plane", v.second), path + ".plane.normal", 1.0);
      } else {
        const auto& v = o.at("box");
        const auto m = r.map(v.first, path + ".box", v.second, {"center_mm", "size_mm", "rotation_deg"});
        ob.kind = planning::ObstacleKind::Box;
        ob.point_W = r.vector3(r.require(m, "center_mm", path + ".box", v.second), path + ".box.center_mm", mm);
        ob.half_extents = 0.5 * r.vector3(r.require(m, "size_mm", path + ".box", v.second), path + ".box.size_mm", mm);
        if (m.count("rotation_deg"))
          ob.R_WB = rotation_xyz(r.vector3(m.at("rotation_deg"), path + ".box.rotation_deg", units::kPi / 180.0));
      }
      s.obstacles.push_back(ob);
    }
  }
  try {
    planning::validate_scene(s);
  } catch (const InvalidArgument& e) {
    // Point at the line of the key the message names (the longest one it contains).
    std::string key;
    int line = 0;
    const std::string what = e.what();
    for (const auto& [k, l] : lines)
      if (what.find(k) != std::string::npos && k.size() > key.size()) key = k, line = l;
    throw ParseError(file_name, line, key, what.rfind("scene: ", 0) == 0 ? what.substr(7) : what);
  }
  return s;
}

planning::Scene load_scene(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, 0, "", "cannot read the scene file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scene(ss.str(), path);
}

std::string default_scene_path() { return (std::filesystem::path(data_directory()) / "scenes" / "combustor.yaml").string(); }

planning::Path load_waypoint_path(const std::string& path) {
  const CsvTable t = read_csv(path);
  const size_t x = t.column("x_mm"), y = t.column("y_mm"), z = t.column("z_mm");
  std::vector<Vector3> points;
  for (const CsvRow& row : t.rows) points.emplace_back(row.values[x] * 1e-3, row.values[y] * 1e-3, row.values[z] * 1e-3);
  try {
    return planning::path_from_waypoints(points);
  } catch (const InvalidArgument& e) {
    throw ParseError(path, t.rows.empty() ? t.header_line : t.rows.back().line, "", e.what());
  }
}

}  // namespace slender::io
