// Kinematics: section configurations, forward kinematics, cable lengths and their Jacobians
// (kinematics/configuration.hpp, forward_kinematics.hpp, cable_kinematics.hpp).
#include <optional>

#include <fmt/format.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "slender/core/error.hpp"
#include "slender/core/paper.hpp"
#include "slender/kinematics/cable_kinematics.hpp"
#include "slender/kinematics/forward_kinematics.hpp"

namespace slender::python {

namespace {

/// What slender.forward returns: numpy arrays, copied out of the library's result.
struct ForwardResult {
  VectorX joint_angles;
  py::array_t<double> X_WD;
  Eigen::Matrix4d X_WT;
  std::optional<Matrix6X> J_T_q;
};

ForwardResult forward(const Robot& robot, const Eigen::Ref<const VectorX>& q, bool with_jacobian) {
  const VectorX checked = checked_joint_angles(robot.get(), q, "q");
  const auto kin = kinematics::forward(robot.get(), checked, with_jacobian);
  ForwardResult r{checked, stack_of(kin.X_WD), matrix_of(kin.X_WT), std::nullopt};
  if (with_jacobian) r.J_T_q = kin.J_T_q;
  return r;
}

MatrixX shape(const Robot& robot, const std::string& name, double cc_radius) {
  // The CLI's --shape (straight or cc, model-notes §5) and --cc-radius-mm, in m.
  if (name == "straight") return sections_to_array(kinematics::straight_configuration(robot.get()));
  if (name == "cc") return sections_to_array(kinematics::cc_configuration(robot.get(), cc_radius));
  throw InvalidArgument(fmt::format("shape: '{}' is not a named configuration: straight or cc", name));
}

}  // namespace

void bind_kinematics(py::module_& m) {
  py::class_<ForwardResult>(m, "ForwardKinematics", "What slender.forward returns (frames in W, lengths in m)")
      .def_readonly("joint_angles", &ForwardResult::joint_angles, "q [rad], shape (coordinate_count,)")
      .def_readonly("X_WD", &ForwardResult::X_WD,
                    "Every disk frame in W, shape (disk_count, 4, 4): [0] the base disk, [i+1] the distal disk of "
                    "joint i [m]")
      .def_readonly("X_WT", &ForwardResult::X_WT, "The tool frame in W, shape (4, 4) [m]")
      .def_readonly("J_T_q", &ForwardResult::J_T_q,
                    "Tool Jacobian in W, shape (6, coordinate_count): rows 0–2 ∂p_WT/∂q [m/rad], rows 3–5 the tool's "
                    "angular velocity per unit q̇ [1]; None unless with_jacobian=True");

  m.def("forward", &forward, py::arg("robot"), py::arg("q"), py::arg("with_jacobian") = false,
        "Forward kinematics (paper eq. 6–12) at joint coordinates q [rad], shape (coordinate_count,): every disk\n"
        "frame X_WD and the tool frame X_WT in W, and with with_jacobian=True the tool Jacobian J_T_q.\n"
        "Raises slender.InvalidArgument for a q of the wrong length, a value that is not finite or one beyond\n"
        "its joint's interlock (the CLI's words for --joints-deg).");
  m.def(
      "cable_length_changes",
      [](const Robot& robot, const Eigen::Ref<const VectorX>& q) {
        return kinematics::cable_length_changes(robot.get(), checked_joint_angles(robot.get(), q, "q"));
      },
      py::arg("robot"), py::arg("q"),
      "Every cable's geometric length change ΔL [m], shape (cable_count,), in the robot file's cable order;\n"
      "positive when the cable's path through the arm gets longer (the motor's displacement is −ΔL; eq. 3–5).");
  m.def(
      "cable_jacobian",
      [](const Robot& robot, const Eigen::Ref<const VectorX>& q) {
        return kinematics::cable_jacobian(robot.get(), checked_joint_angles(robot.get(), q, "q"));
      },
      py::arg("robot"), py::arg("q"), "J_L_q = ∂ΔL/∂q [m/rad], shape (cable_count, coordinate_count).");

  m.def("shape", &shape, py::arg("robot"), py::arg("name") = "straight", py::arg("cc_radius") = paper::kCcRadius,
        "A named section configuration, as the CLI's --shape: 'straight', or 'cc' (model-notes §5: section 1 at\n"
        "+90°, the others along a C of radius cc_radius [m] bent towards −y). Returns (θ, φ) [rad] per section,\n"
        "shape (section_count, 2); φ is 0 for 1-DoF sections.");
  m.def(
      "joints_from_sections",
      [](const Robot& robot, const Eigen::Ref<const MatrixX>& sections, bool clamp) {
        return kinematics::joints_from_sections(robot.get(), sections_from_array(robot.get(), sections, "sections"),
                                                clamp);
      },
      py::arg("robot"), py::arg("sections"), py::arg("clamp") = false,
      "Splits each section's (θ, φ) [rad] (shape (section_count, 2)) evenly over its joints: q [rad], shape\n"
      "(coordinate_count,). Raises slender.InvalidArgument when a joint would pass its interlock, unless clamp.");
  m.def(
      "sections_from_joints",
      [](const Robot& robot, const Eigen::Ref<const VectorX>& q) {
        return sections_to_array(kinematics::sections_from_joints(robot.get(), checked_joint_angles(robot.get(), q, "q")));
      },
      py::arg("robot"), py::arg("q"),
      "Sums the joints of each section back into (θ, φ) [rad], shape (section_count, 2); φ = 0 when θ = 0.");
  m.def(
      "configuration_numbers",
      [](const Robot& robot, const Eigen::Ref<const MatrixX>& sections) {
        return kinematics::configuration_numbers(robot.get(), sections_from_array(robot.get(), sections, "sections"));
      },
      py::arg("robot"), py::arg("sections"),
      "The configuration as robot.dof numbers [rad], in section order: θ of a 1-DoF section, (θ·cos φ, θ·sin φ)\n"
      "of a 2-DoF section (smooth through straight).");
}

}  // namespace slender::python
