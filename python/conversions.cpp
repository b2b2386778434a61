// The argument checks and numpy conversions the binding files share (bindings.hpp).
#include <cmath>

#include <fmt/format.h>

#include "bindings.hpp"
#include "slender/core/error.hpp"
#include "slender/io/configuration_input.hpp"
#include "slender/io/statics_input.hpp"
#include "slender/io/text_table.hpp"

namespace slender::python {

VectorX checked_joint_angles(const model::RobotModel& model, const Eigen::Ref<const VectorX>& q, const std::string& what) {
  // The CLI's words for --joints-deg (io::parse_joints_deg), the argument's name for the flag's.
  if (q.size() != model.coordinate_count())
    throw InvalidArgument(io::joint_count_message(model, what, static_cast<std::size_t>(q.size())));
  for (Eigen::Index i = 0; i < q.size(); ++i)
    if (!std::isfinite(q[i])) throw InvalidArgument(fmt::format("{}: item {} '{}' is not a number", what, i + 1, q[i]));
  VectorX checked = q;
  kinematics::check_joint_limits(model, checked);
  return checked;
}

kinematics::SectionConfiguration sections_from_array(const model::RobotModel& model,
                                                     const Eigen::Ref<const MatrixX>& sections, const std::string& what) {
  if (sections.rows() != model.section_count() || sections.cols() != 2)
    throw InvalidArgument(fmt::format("{}: expected an array of shape ({}, 2), (θ, φ) [rad] per section, got ({}, {})",
                                      what, model.section_count(), sections.rows(), sections.cols()));
  kinematics::SectionConfiguration configuration(model.section_count());
  for (int s = 0; s < model.section_count(); ++s) {
    const bool two_dof = model.sections()[s].dof == 2;
    if (!std::isfinite(sections(s, 0)) || (two_dof && !std::isfinite(sections(s, 1))))
      throw InvalidArgument(fmt::format("{}: section {} is not a finite number", what, s + 1));
    configuration[s] = {sections(s, 0), two_dof ? sections(s, 1) : 0.0};
  }
  return configuration;
}

MatrixX sections_to_array(const kinematics::SectionConfiguration& configuration) {
  MatrixX a(static_cast<Eigen::Index>(configuration.size()), 2);
  for (size_t s = 0; s < configuration.size(); ++s) a.row(static_cast<Eigen::Index>(s)) << configuration[s].theta, configuration[s].phi;
  return a;
}

Eigen::Matrix4d matrix_of(const Isometry3& X) { return X.matrix(); }

py::array_t<double> stack_of(const std::vector<Isometry3>& frames) {
  py::array_t<double> out({static_cast<py::ssize_t>(frames.size()), py::ssize_t{4}, py::ssize_t{4}});
  auto a = out.mutable_unchecked<3>();
  for (size_t i = 0; i < frames.size(); ++i) {
    const Eigen::Matrix4d& X = frames[i].matrix();
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) a(static_cast<py::ssize_t>(i), r, c) = X(r, c);
  }
  return out;
}

namespace {

// The CLI's words for a flag checked by non_negative() or positive() (apps/slender/cli.cpp).
void check_above(double value, bool open, const std::string& what, const std::string& unit) {
  const char* range = open ? "> 0" : "≥ 0";
  if (!std::isfinite(value))
    throw InvalidArgument(fmt::format("{}: {} is not a finite number (must be {}) [{}]", what, value, range, unit));
  if (open ? !(value > 0) : value < 0)
    throw InvalidArgument(fmt::format("{}: {} is out of range (must be {}) [{}]", what, io::readable_number(value), range, unit));
}

}  // namespace

void check_non_negative(double value, const std::string& what, const std::string& unit) {
  check_above(value, false, what, unit);
}

void check_positive(double value, const std::string& what, const std::string& unit) {
  check_above(value, true, what, unit);
}

Conditions conditions(const Robot& robot, double payload_kg, const std::optional<Vector3>& tool_force_W,
                      const std::optional<Vector3>& tool_moment_W, const std::string& friction,
                      const std::optional<statics::Options>& options) {
  Conditions c;
  check_non_negative(payload_kg, "payload_kg", "kg");
  c.load.payload_mass = payload_kg;
  if (tool_force_W) c.load.tool_force_W = *tool_force_W;
  if (tool_moment_W) c.load.tool_moment_W = *tool_moment_W;
  c.directions = io::parse_friction_directions(robot.get(), friction);
  if (options) c.options = *options;
  c.options.progress = nullptr;  // no Python callback: the solve runs without the GIL
  c.options.validate();
  return c;
}

kinematics::SectionConfiguration held_configuration(const model::RobotModel& model, const std::optional<MatrixX>& sections,
                                                    const std::optional<VectorX>& q, const std::string& what) {
  if (sections && q) throw InvalidArgument(what + ": give sections or q, not both");
  return sections ? sections_from_array(model, *sections, "sections")
         : q      ? kinematics::sections_from_joints(model, checked_joint_angles(model, *q, "q"))
                  : kinematics::straight_configuration(model);
}

py::object json_to_python(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

}  // namespace slender::python
