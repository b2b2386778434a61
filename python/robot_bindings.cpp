// slender.load_robot, slender.parse_robot and slender.Robot (io/robot_file.hpp, model/robot_model.hpp).
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "slender/io/robot_file.hpp"
#include "slender/kinematics/configuration.hpp"

namespace slender::python {

namespace {

Robot load(const std::optional<std::string>& path) {
  // As the CLI's --robot: no path, the default robot of the data directory.
  const std::string file = path ? *path : io::default_robot_path();
  return {std::make_shared<const model::RobotModel>(io::load_robot(file)), file};
}

std::vector<std::string> cable_names(const Robot& r) {
  std::vector<std::string> names;
  for (const auto& c : r.get().cables()) names.push_back(c.name);
  return names;
}

std::vector<std::string> section_names(const Robot& r) {
  std::vector<std::string> names;
  for (const auto& s : r.get().sections()) names.push_back(s.name);
  return names;
}

std::vector<int> section_dofs(const Robot& r) {
  std::vector<int> dofs;
  for (const auto& s : r.get().sections()) dofs.push_back(s.dof);
  return dofs;
}

Eigen::MatrixX2d joint_limits(const Robot& r) {
  Eigen::MatrixX2d limits(r.get().coordinate_count(), 2);
  for (const auto& j : r.get().joints())
    for (int k = 0; k < j.dof; ++k) limits.row(j.coordinate + k) << j.lower_of(k), j.upper_of(k);
  return limits;
}

}  // namespace

void bind_robot(py::module_& m) {
  py::class_<Robot>(m, "Robot",
                    "A compiled, immutable robot (model::RobotModel). Load one with slender.load_robot(); every "
                    "function of the module takes it as its first argument.")
      .def_property_readonly("name", [](const Robot& r) { return r.get().description().name; }, "The robot file's name")
      .def_property_readonly("path", [](const Robot& r) { return r.path; },
                             "The file it was loaded from ('' when parsed from text)")
      .def_property_readonly("dof", [](const Robot& r) { return r.get().dof(); },
                             "Section-configuration numbers: 1 per 1-DoF section, 2 per 2-DoF section")
      .def_property_readonly("coordinate_count", [](const Robot& r) { return r.get().coordinate_count(); },
                             "Joint coordinates: the length of q")
      .def_property_readonly("coordinate_names",
                             [](const Robot& r) { return kinematics::coordinate_names(r.get()); },
                             "The name of each joint coordinate: 's2j7' (a 1-DoF joint), 's1j3.bend_x', 's1j3.bend_y', "
                             "'s1j3.twist' (a continuous joint)")
      .def_property_readonly("joint_count", [](const Robot& r) { return r.get().joint_count(); })
      .def_property_readonly("section_count", [](const Robot& r) { return r.get().section_count(); })
      .def_property_readonly("cable_count", [](const Robot& r) { return r.get().cable_count(); })
      .def_property_readonly("disk_count", [](const Robot& r) { return r.get().joint_count() + 1; },
                             "Disk frames X_WD: the base disk and the distal disk of every joint")
      .def_property_readonly("cable_names", &cable_names, "Every cable's name, in the robot file's order")
      .def_property_readonly("section_names", &section_names, "'1', '2', ... as the paper counts")
      .def_property_readonly("section_dofs", &section_dofs, "Each section's DoF (1 or 2)")
      .def_property_readonly("total_length", [](const Robot& r) { return r.get().total_length(); },
                             "Length of the arm along its backbone [m]")
      .def_property_readonly("outer_diameter", [](const Robot& r) { return r.get().outer_diameter(); }, "[m]")
      .def_property_readonly("tool_mass", [](const Robot& r) { return r.get().tool_mass(); }, "[kg]")
      .def_property_readonly("gravity_W", [](const Robot& r) { Vector3 g = r.get().gravity_W(); return g; },
                             "Gravity in W [m/s²], shape (3,)")
      .def_property_readonly("joint_limits", &joint_limits,
                             "Interlock limits of every coordinate, shape (coordinate_count, 2): lower, upper [rad]")
      .def_property_readonly("X_WB", [](const Robot& r) { return matrix_of(r.get().X_WB()); },
                             "The base disk in W, shape (4, 4) [m]")
      .def_property_readonly("X_LT", [](const Robot& r) { return matrix_of(r.get().X_LT()); },
                             "The tool in the last disk's frame, shape (4, 4) [m]")
      .def("__repr__", [](const Robot& r) {
        return "<slender.Robot '" + r.get().description().name + "': " + std::to_string(r.get().section_count()) +
               " sections, " + std::to_string(r.get().dof()) + " DoF, " + std::to_string(r.get().cable_count()) +
               " cables>";
      });

  m.def("load_robot", &load, py::arg("path") = py::none(),
        "Reads, validates and compiles a robot file (YAML, docs/robot-file.md). path=None: the default robot\n"
        "robots/aeroengine-16dof.yaml of the data directory ($SLENDER_DATA_DIR, else the source tree or the\n"
        "install prefix), as the CLI's --robot. Raises slender.ParseError naming file, line and key.");
  m.def(
      "parse_robot",
      [](const std::string& yaml_text, const std::string& file_name) {
        return Robot{std::make_shared<const model::RobotModel>(io::parse_robot(yaml_text, file_name)), ""};
      },
      py::arg("yaml_text"), py::arg("file_name") = "<string>",
      "A robot from the text of a robot file; file_name is what messages call it. Raises slender.ParseError.");
  m.def("default_robot_path", &io::default_robot_path, "The default robot file's path");
  m.def("data_directory", &io::data_directory, "The directory holding robots/, scenes/ and data/");
}

}  // namespace slender::python
