#pragma once
// What the binding files share: the robot handle, the argument checks (with the CLI's wording, so
// that a bad value reads the same from Python as from the command line) and the numpy conversions.
// No computing of its own: every number comes from the library.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "slender/core/types.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/model/robot_model.hpp"
#include "slender/statics/statics_types.hpp"

namespace slender::python {

namespace py = pybind11;

/// A compiled robot, shared by every result that needs it (immutable, so safe across threads).
struct Robot {
  std::shared_ptr<const model::RobotModel> model;
  std::string path;  ///< the file it was loaded from ("" when parsed from text)
  const model::RobotModel& get() const { return *model; }
};

/// Joint coordinates q [rad] as the library takes them: the robot's coordinate count, every value
/// finite and within its joint's interlocks. @throws InvalidArgument naming `what` (the argument).
VectorX checked_joint_angles(const model::RobotModel& model, const Eigen::Ref<const VectorX>& q, const std::string& what);

/// A section configuration from an (s, 2) array of (θ, φ) [rad] (φ read only for 2-DoF sections).
/// @throws InvalidArgument for a wrong shape or a value that is not finite.
kinematics::SectionConfiguration sections_from_array(const model::RobotModel& model,
                                                     const Eigen::Ref<const MatrixX>& sections, const std::string& what);
/// The (s, 2) array of (θ, φ) [rad] of a section configuration (φ = 0 for 1-DoF sections).
MatrixX sections_to_array(const kinematics::SectionConfiguration& configuration);

/// A homogeneous 4 × 4 matrix of a transform.
Eigen::Matrix4d matrix_of(const Isometry3& X);
/// An (n, 4, 4) array of transforms.
py::array_t<double> stack_of(const std::vector<Isometry3>& frames);

/// The (n, width) array whose row i is row(steps[i]), a vector of `width` (a plan's or a closed loop's
/// steps as numpy rows).
template <class Steps, class F>
MatrixX rows_of(const Steps& steps, Eigen::Index width, F row) {
  MatrixX a(static_cast<Eigen::Index>(steps.size()), width);
  Eigen::Index i = 0;
  for (const auto& s : steps) a.row(i++) = row(s).transpose();
  return a;
}
/// The (n,) array of value(steps[i]), of scalar type T.
template <class T = double, class Steps, class F>
Eigen::Matrix<T, Eigen::Dynamic, 1> column_of(const Steps& steps, F value) {
  Eigen::Matrix<T, Eigen::Dynamic, 1> v(static_cast<Eigen::Index>(steps.size()));
  Eigen::Index i = 0;
  for (const auto& s : steps) v[i++] = value(s);
  return v;
}

/// Refuses a keyword value outside its range as the CLI refuses a flag's ("payload_kg: -1 is out of
/// range (must be ≥ 0) [kg]"). @throws InvalidArgument.
void check_non_negative(double value, const std::string& what, const std::string& unit);
/// The same for a value that must be > 0 ("radius: inf is not a finite number (must be > 0) [m]").
void check_positive(double value, const std::string& what, const std::string& unit);

/// The load, friction directions and solver options every solve takes as keyword arguments.
struct Conditions {
  statics::Load load;
  std::vector<statics::FrictionDirection> directions;
  statics::Options options;
};
/// payload_kg at the tool [kg] (≥ 0), tool_force_W [N] and tool_moment_W [N·m] in W, friction as the
/// CLI's --friction, options (validated; no progress callback: the solve runs without the GIL).
/// @throws InvalidArgument with the CLI's words.
Conditions conditions(const Robot& robot, double payload_kg, const std::optional<Vector3>& tool_force_W,
                      const std::optional<Vector3>& tool_moment_W, const std::string& friction,
                      const std::optional<statics::Options>& options);

/// The configuration a solve holds: `sections`, or `q` summed back into its sections as the CLI
/// does; neither, the straight shape. `what` names the function in the message for both.
kinematics::SectionConfiguration held_configuration(const model::RobotModel& model, const std::optional<MatrixX>& sections,
                                                    const std::optional<VectorX>& q, const std::string& what);

/// A JSON document of io/ (the CLI's --json output) as Python objects (dict, list, float, ...), by
/// Python's json module: the numbers round-trip exactly.
py::object json_to_python(const nlohmann::json& j);

void bind_robot(py::module_& m);
void bind_kinematics(py::module_& m);
void bind_statics(py::module_& m);
void bind_planning(py::module_& m);
void bind_experiments(py::module_& m);
void bind_control(py::module_& m);

}  // namespace slender::python
