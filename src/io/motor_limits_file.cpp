// Reading motor-limits files through the common YAML reader (file:line:key in every message).
#include "slender/io/motor_limits_file.hpp"

#include <limits>

#include <fmt/format.h>

#include "io/detail/yaml_reader.hpp"
#include "slender/core/error.hpp"

namespace slender::io {

namespace {

using namespace detail;

constexpr int kFormatVersion = 1;
constexpr Unit kMmPerSecond{"mm/s", "mm_s", "m_s", Scale::Decimal, -3};
/// Every limit is a positive number (a negative or zero limit is a typo, not a setting), below a
/// bound no cable drive reaches.
constexpr Range kSpeed = Range::open(0.0, 10.0);           // [m/s]
constexpr Range kAccelerationRange = Range::open(0.0, 1e3);  // [m/s²]
constexpr Range kTravel = Range::open(0.0, 1.0);           // [m]
constexpr Range kTension = Range::open(0.0, 1e5);          // [N]
constexpr Range kFloor = Range::closed_open(0.0, 1e5);     // [N]

const std::vector<std::string> kLimitKeys = {"max_speed_mm_s", "max_acceleration_m_s2", "tension_floor_n", "rated_load_n",
                                             "following_error_mm"};

/// The keys of one map of limits onto `u`.
void read_limits(const Context& c, const MapView& m, control::UnitLimits& u, bool& floor_given, bool& rated_given) {
  m.check_unknown();
  if (const Entry* e = m.find("max_speed_mm_s")) u.max_speed = read_number(c, *e, kMmPerSecond, kSpeed);
  if (const Entry* e = m.find("max_acceleration_m_s2")) u.max_acceleration = read_number(c, *e, kAcceleration, kAccelerationRange);
  if (const Entry* e = m.find("following_error_mm")) u.following_error = read_number(c, *e, kMm, kTravel);
  if (const Entry* e = m.find("tension_floor_n")) {
    u.tension_floor = read_number(c, *e, kNewton, kFloor);
    floor_given = true;
  }
  if (const Entry* e = m.find("rated_load_n")) {
    u.rated_load = read_number(c, *e, kNewton, kTension);
    rated_given = true;
  }
}

}  // namespace

control::MotorLimits parse_motor_limits(const std::string& yaml_text, const std::string& file_name,
                                        const model::RobotModel& model) {
  const Context c(file_name);
  const YAML::Node root = load_document(c, yaml_text, "a motor-limits file");
  if (!root.IsDefined() || root.IsNull())
    c.fail(1, "", "the file holds no motor limits; it should start with 'format_version: 1'");
  const MapView top(c, root, "", 1, {"format_version", "defaults", "cables"}, "a motor-limits file");
  const Entry& version = top.require("format_version");
  if (!version.value.IsScalar() || version.value.Scalar() != std::to_string(kFormatVersion))
    c.fail(version.line, "format_version", fmt::format("this build reads motor-limits format {} only", kFormatVersion));
  top.check_unknown();

  control::MotorLimits limits = control::MotorLimits::from_model(model);
  control::UnitLimits common = limits.units.front();
  bool common_floor = false, common_rated = false;
  int defaults_line = 1;
  if (const Entry* e = top.find("defaults")) {
    defaults_line = e->line;
    read_limits(c, MapView(c, *e, kLimitKeys, "defaults"), common, common_floor, common_rated);
  }
  for (int k = 0; k < model.cable_count(); ++k) {
    control::UnitLimits& u = limits.units[k];
    u.max_speed = common.max_speed;
    u.max_acceleration = common.max_acceleration;
    u.following_error = common.following_error;
    if (common_floor) u.tension_floor = common.tension_floor;
    if (common_rated) u.rated_load = common.rated_load;
  }
  std::vector<int> lines(model.cable_count(), defaults_line);
  if (const Entry* e = top.find("cables")) {
    std::vector<std::string> names;
    for (const model::Cable& cable : model.cables()) names.push_back(cable.name);
    const MapView cables(c, *e, names, "cables");
    cables.check_unknown();  // a cable the robot does not have
    for (const Entry& entry : cables.entries()) {
      int k = 0;
      while (model.cables()[k].name != entry.key) ++k;
      bool floor = false, rated = false;
      read_limits(c, MapView(c, entry, kLimitKeys, "a cable's limits"), limits.units[k], floor, rated);
      lines[k] = entry.line;
    }
  }
  // A floor at or above a rating leaves no working tension: name the cable where it was set.
  for (int k = 0; k < model.cable_count(); ++k) {
    const control::UnitLimits& u = limits.units[k];
    if (u.tension_floor >= u.rated_load)
      c.fail(lines[k], fmt::format("cables.{}.tension_floor_n", model.cables()[k].name),
             fmt::format("the floor {} N is not below the rated load {} N", u.tension_floor, u.rated_load));
  }
  return limits;
}

control::MotorLimits load_motor_limits(const std::string& path, const model::RobotModel& model) {
  return parse_motor_limits(read_text_file(path, "motor-limits file"), path, model);
}

}  // namespace slender::io
