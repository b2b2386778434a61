#include "slender/io/scene_file.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "io/detail/yaml_reader.hpp"
#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/io/csv.hpp"
#include "slender/io/robot_file.hpp"

namespace slender::io {

namespace {

using namespace detail;

constexpr int kFormatVersion = 1;

// Physical ranges of the scene's numbers, in SI: an engine and its tools are smaller than 10 m.
constexpr double kMaxLength = 10.0;
constexpr Range kLength = Range::open(0.0, kMaxLength);
constexpr Range kLengthOrZero = Range::closed_open(0.0, kMaxLength);
constexpr Range kOffset = Range::open(-kMaxLength, kMaxLength);
constexpr Range kPosition = Range::open(-kMaxLength, kMaxLength);
constexpr Range kDirection = Range::symmetric(1e3);  ///< unit-free, normalised on reading
constexpr Range kAngle = Range::symmetric(2.0 * units::kPi);
constexpr Range kMass = Range::closed_open(0.0, 10.0);

/// The scene's maps through the common reader; records every key's line for the checks of
/// planning::validate_scene(), whose messages name keys.
class SceneReader {
 public:
  SceneReader(const Context& c, OriginMap& origins) : c_(c), origins_(origins) {}

  /// The map at e, its keys checked against known. Names itself by its path in messages.
  MapView map(const Entry& e, std::vector<std::string> known) const { return map(e.value, e.path, e.line, std::move(known)); }
  MapView map(const YAML::Node& node, const std::string& path, int line, std::vector<std::string> known) const {
    MapView m(c_, node, path, line, std::move(known), path.empty() ? "a scene" : path);
    m.check_unknown();
    m.record(origins_);
    return m;
  }
  /// Reads key into target when the map gives it; a required key must be given.
  void number(const MapView& m, const char* key, double& target, const Unit& unit, const Range& range,
              bool required = true) const {
    if (const Entry* e = entry(m, key, required)) target = read_number(c_, *e, unit, range);
  }
  void vector3(const MapView& m, const char* key, Vector3& target, const Unit& unit, const Range& range,
               bool required = true) const {
    if (const Entry* e = entry(m, key, required)) target = read_vector3(c_, *e, unit, range);
  }
  const Entry* entry(const MapView& m, const char* key, bool required) const { return required ? &m.require(key) : m.find(key); }
  const Context& context() const { return c_; }

 private:
  const Context& c_;
  OriginMap& origins_;
};

Matrix3 rotation_xyz(const Vector3& angles) {
  return (Eigen::AngleAxisd(angles.x(), Vector3::UnitX()) * Eigen::AngleAxisd(angles.y(), Vector3::UnitY()) *
          Eigen::AngleAxisd(angles.z(), Vector3::UnitZ()))
      .toRotationMatrix();
}

planning::Obstacle parse_obstacle(const SceneReader& r, const YAML::Node& node, std::size_t index, int list_line) {
  const std::string path = fmt::format("obstacles[{}]", index);
  const int line = line_of(node, list_line);
  const MapView o = r.map(node, path, line, {"name", "cylinder", "plane", "box"});
  planning::Obstacle ob;
  ob.name = o.find("name") ? read_text(r.context(), *o.find("name")) : fmt::format("obstacle {}", index + 1);
  const int kinds = (o.find("cylinder") ? 1 : 0) + (o.find("plane") ? 1 : 0) + (o.find("box") ? 1 : 0);
  if (kinds != 1) r.context().fail(line, path, "an obstacle needs exactly one of cylinder, plane or box");
  if (const Entry* e = o.find("cylinder")) {
    const MapView m = r.map(*e, {"from_mm", "to_mm", "radius_mm"});
    ob.kind = planning::ObstacleKind::Cylinder;
    r.vector3(m, "from_mm", ob.point_W, kMm, kPosition);
    r.vector3(m, "to_mm", ob.point2_W, kMm, kPosition);
    r.number(m, "radius_mm", ob.radius, kMm, kLength);
  } else if (const Entry* p = o.find("plane")) {
    const MapView m = r.map(*p, {"point_mm", "normal"});
    ob.kind = planning::ObstacleKind::Plane;
    r.vector3(m, "point_mm", ob.point_W, kMm, kPosition);
    r.vector3(m, "normal", ob.normal_W, kPlain, kDirection);
  } else {
    const MapView m = r.map(*o.find("box"), {"center_mm", "size_mm", "rotation_deg"});
    ob.kind = planning::ObstacleKind::Box;
    r.vector3(m, "center_mm", ob.point_W, kMm, kPosition);
    Vector3 size = Vector3::Zero();
    r.vector3(m, "size_mm", size, kMm, kLength);
    ob.half_extents = 0.5 * size;
    Vector3 rotation = Vector3::Zero();
    r.vector3(m, "rotation_deg", rotation, kDeg, kAngle, false);
    ob.R_WB = rotation_xyz(rotation);
  }
  return ob;
}

}  // namespace

planning::Scene parse_scene(const std::string& yaml_text, const std::string& file_name) {
  const Context c(file_name, Context::Wording::PlainNumber);
  const YAML::Node root = load_document(c, yaml_text, "a scene file");
  if (!root.IsDefined() || root.IsNull()) c.fail(1, "", "the file holds no scene; it should start with 'format_version: 1'");
  OriginMap origins;
  const SceneReader r(c, origins);
  const MapView top(c, root, "", 1,
                    {"format_version", "name", "combustor", "port", "feed", "tool", "repair_patch", "c_path", "obstacles"},
                    "a scene");
  // The version first: a newer file's keys are not errors of this version.
  const Entry& version = top.require("format_version");
  if (!version.value.IsScalar() || version.value.Scalar() != std::to_string(kFormatVersion))
    c.fail(version.line, "format_version", fmt::format("this build reads scene format {} only", kFormatVersion));
  top.check_unknown();
  top.record(origins);

  planning::Scene s;
  if (const Entry* e = top.find("name")) s.name = read_text(c, *e);

  const MapView cb = r.map(top.require("combustor"), {"engine_axis", "midline_radius_mm", "annulus_height_mm", "axial_depth_mm"});
  if (const Entry* e = cb.find("engine_axis")) {
    const MapView ax = r.map(*e, {"point_mm", "direction"});
    r.vector3(ax, "point_mm", s.combustor.axis_point_W, kMm, kPosition, false);
    r.vector3(ax, "direction", s.combustor.axis_direction_W, kPlain, kDirection, false);
  }
  r.number(cb, "midline_radius_mm", s.combustor.midline_radius, kMm, kLength);
  r.number(cb, "annulus_height_mm", s.combustor.annulus_height, kMm, kLength);
  r.number(cb, "axial_depth_mm", s.combustor.axial_depth, kMm, kLength);

  const MapView port = r.map(top.require("port"), {"entry_mm", "direction", "diameter_mm", "length_mm"});
  r.vector3(port, "entry_mm", s.port.entry_W, kMm, kPosition);
  r.vector3(port, "direction", s.port.direction_W, kPlain, kDirection);
  r.number(port, "diameter_mm", s.port.diameter, kMm, kLength);
  r.number(port, "length_mm", s.port.length, kMm, kLength);

  if (const Entry* e = top.find("feed")) {
    const MapView f = r.map(*e, {"tube_diameter_mm", "travel_mm"});
    r.number(f, "tube_diameter_mm", s.feed.tube_diameter, kMm, kLength, false);
    r.number(f, "travel_mm", s.feed.travel, kMm, kLength, false);
  }
  if (const Entry* e = top.find("tool")) {
    const MapView t = r.map(*e, {"nozzle_offset_mm", "stand_off_mm", "mass_g"});
    r.number(t, "nozzle_offset_mm", s.tool.nozzle_offset, kMm, kLength, false);
    r.number(t, "stand_off_mm", s.tool.stand_off, kMm, kLength, false);
    r.number(t, "mass_g", s.tool.mass, kGram, kMass, false);
  }
  if (const Entry* e = top.find("repair_patch")) {
    const MapView rp = r.map(*e, {"circumferential_offset_mm"});
    // validate_scene() holds it to half the outer liner's circumference.
    r.number(rp, "circumferential_offset_mm", s.repair_patch.circumferential_offset, kMm, kOffset, false);
  }
  if (const Entry* e = top.find("c_path")) {
    const MapView cp = r.map(*e, {"offset_mm", "start_mm", "ramp_mm"});
    // validate_scene() holds the offset within the annulus and the ramp within the C.
    // "auto": the planner chooses it from the loaded arm (planning::choose_c_offset).
    const Entry* offset = cp.find("offset_mm");
    if (offset && offset->value.IsScalar() && offset->value.Scalar() == "auto")
      s.c_path.auto_offset = true;
    else
      r.number(cp, "offset_mm", s.c_path.offset, kMm, kOffset, false);
    r.number(cp, "start_mm", s.c_path.start, kMm, kLengthOrZero, false);
    r.number(cp, "ramp_mm", s.c_path.ramp, kMm, kLength, false);
  }
  if (const Entry* e = top.find("obstacles")) {
    const YAML::Node& list = require_list(c, *e, "obstacles");
    for (std::size_t i = 0; i < list.size(); ++i) s.obstacles.push_back(parse_obstacle(r, list[i], i, e->line));
  }
  try {
    planning::validate_scene(s);
  } catch (const InvalidArgument& e) {
    // Point at the line of the key the message names (the longest one it contains).
    std::string key;
    int line = 0;
    const std::string what = e.what();
    for (const auto& [k, origin] : origins)
      if (what.find(k) != std::string::npos && k.size() > key.size()) key = k, line = origin.line;
    throw ParseError(file_name, line, key, what.rfind("scene: ", 0) == 0 ? what.substr(7) : what);
  }
  return s;
}

planning::Scene load_scene(const std::string& path) { return parse_scene(detail::read_text_file(path, "scene file"), path); }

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
