// The validation experiments and the fits: test i's friction data and fit as numpy arrays
// (io/friction_csv.hpp, calibration/friction_fit.hpp), and the four experiments and the parameter
// fit as the CLI runs them, each a report whose JSON is the CLI's (io/experiment_run.hpp). The
// requests are in SI here; they become the experiment structs' mm and g at the boundary.
#include <optional>

#include <fmt/format.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/io/experiment_run.hpp"
#include "slender/io/friction_csv.hpp"
#include "slender/io/robot_file.hpp"

namespace slender::python {

namespace {

using io::ExperimentReport;

/// Test-i data as arrays [SI], one entry per sample.
struct FrictionData {
  VectorX cable_angle, weight_force, load_cell_force;
  std::vector<int> rows;
  std::vector<std::string> comments;
  std::string source;
};

FrictionData load_friction_data(const std::optional<std::string>& path) {
  // As `experiment friction --data`: none, the synthetic set of the data directory.
  const io::FrictionCsv csv = io::load_friction_csv(
      path ? *path : io::data_directory() + "/data/friction-test-i-synthetic.csv");
  FrictionData d;
  const auto& samples = csv.dataset.samples;
  const auto n = static_cast<Eigen::Index>(samples.size());
  d.cable_angle.resize(n), d.weight_force.resize(n), d.load_cell_force.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    d.cable_angle[i] = samples[static_cast<size_t>(i)].cable_angle;
    d.weight_force[i] = samples[static_cast<size_t>(i)].weight_force;
    d.load_cell_force[i] = samples[static_cast<size_t>(i)].load_cell_force;
    d.rows.push_back(samples[static_cast<size_t>(i)].row);
  }
  d.comments = csv.comments;
  d.source = csv.dataset.source;
  return d;
}

calibration::FrictionFit fit_friction(const VectorX& cable_angle, const VectorX& weight_force,
                                      const VectorX& load_cell_force, const std::optional<std::vector<int>>& rows,
                                      const std::string& source, double angle_tolerance) {
  const auto n = cable_angle.size();
  if (weight_force.size() != n || load_cell_force.size() != n || (rows && static_cast<Eigen::Index>(rows->size()) != n))
    throw InvalidArgument(fmt::format("fit_friction: cable_angle, weight_force, load_cell_force (and rows) must have one "
                                      "entry per sample: got {}, {}, {}{}",
                                      n, weight_force.size(), load_cell_force.size(),
                                      rows ? fmt::format(", {}", rows->size()) : std::string()));
  calibration::FrictionDataset dataset;
  dataset.source = source;
  for (Eigen::Index i = 0; i < n; ++i)
    dataset.samples.push_back({cable_angle[i], weight_force[i], load_cell_force[i],
                               rows ? (*rows)[static_cast<size_t>(i)] : static_cast<int>(i) + 1});
  calibration::FitOptions options;
  options.angle_tolerance = angle_tolerance;
  options.validate();
  return calibration::fit_friction(dataset, options);
}

io::ExperimentRig rig(const std::optional<std::string>& robot, const std::string& rig_name, const std::string& out_dir) {
  return {robot ? *robot : std::string(), io::parse_rig(rig_name), out_dir};
}

std::string grams_list(const std::vector<double>& masses_kg) {
  std::string text;
  for (double m : masses_kg) {
    check_non_negative(m, "payloads_kg", "kg");
    text += (text.empty() ? "" : ",") + fmt::format("{:.17g}", units::kg_to_g(m));
  }
  return text;
}

ExperimentReport friction_experiment(const std::optional<std::string>& data, const std::optional<std::string>& robot,
                                     const std::optional<std::string>& write_robot, const std::string& out_dir) {
  io::FrictionExperiment e{data ? *data : std::string(), write_robot ? *write_robot : std::string()};
  py::gil_scoped_release release;
  return io::run_friction_experiment(rig(robot, "vertical", out_dir), e);
}

ExperimentReport section_experiment(const std::optional<std::string>& measured, const std::optional<int>& steps,
                                    double payload_kg, const std::optional<std::string>& robot,
                                    const std::string& rig_name,
                                    const std::string& out_dir) {
  check_non_negative(payload_kg, "payload_kg", "kg");
  io::SectionExperiment e;
  if (measured) e.measured = *measured;
  if (steps) {
    if (*steps < 1) throw InvalidArgument(fmt::format("steps: {} is out of range (must be ≥ 1)", *steps));
    e.steps = *steps, e.steps_given = true;
  }
  e.payload_g = units::kg_to_g(payload_kg);
  py::gil_scoped_release release;
  return io::run_section_experiment(rig(robot, rig_name, out_dir), e);
}

ExperimentReport cc_experiment(const std::optional<std::string>& measured, double radius, double payload_kg,
                               const std::optional<std::string>& robot, const std::string& rig_name,
                               const std::string& out_dir) {
  check_non_negative(payload_kg, "payload_kg", "kg");
  check_positive(radius, "radius", "m");
  io::CcExperiment e;
  if (measured) e.measured = *measured;
  e.radius_mm = units::m_to_mm(radius);
  e.payload_g = units::kg_to_g(payload_kg);
  py::gil_scoped_release release;
  return io::run_cc_experiment(rig(robot, rig_name, out_dir), e);
}

ExperimentReport stiffness_experiment(const std::optional<std::string>& measured, double radius,
                                      const std::optional<std::vector<double>>& payloads_kg,
                                      const std::optional<std::string>& robot, const std::string& rig_name,
                                      const std::string& out_dir) {
  check_positive(radius, "radius", "m");
  io::StiffnessExperiment e;
  if (measured) e.measured = *measured;
  e.radius_mm = units::m_to_mm(radius);
  if (payloads_kg) e.payloads_g = grams_list(*payloads_kg);
  py::gil_scoped_release release;
  return io::run_stiffness_experiment(rig(robot, rig_name, out_dir), e);
}

ExperimentReport fit(const std::vector<std::string>& measured, const std::string& params, double radius,
                     int max_iterations, const std::optional<std::string>& write_robot,
                     const std::optional<std::string>& robot, const std::string& rig_name) {
  check_positive(radius, "radius", "m");
  io::FitExperiment e;
  e.measured = measured;
  e.params = params;
  e.radius_mm = units::m_to_mm(radius);
  e.max_iterations = max_iterations;
  if (write_robot) e.write_robot = *write_robot;
  py::gil_scoped_release release;
  return io::run_fit_experiment(rig(robot, rig_name, ""), e);
}

}  // namespace

void bind_experiments(py::module_& m) {
  py::class_<FrictionData>(m, "FrictionData", "Test-i readings [SI], one entry per sample, in the file's order")
      .def_readonly("cable_angle", &FrictionData::cable_angle, "θ, the cable's turn at the hole [rad], (n,)")
      .def_readonly("weight_force", &FrictionData::weight_force, "W, the hanging weight's force [N], (n,)")
      .def_readonly("load_cell_force", &FrictionData::load_cell_force, "F, the load cell at slip [N], (n,)")
      .def_readonly("rows", &FrictionData::rows, "Each sample's line in the file")
      .def_readonly("comments", &FrictionData::comments, "The file's comment lines ('SYNTHETIC ...')")
      .def_readonly("source", &FrictionData::source, "The file name");
  m.def("load_friction_data", &load_friction_data, py::arg("path") = py::none(),
        "Reads a test-i CSV (cable_angle_deg, weight_kg or weight_n, load_cell_n; docs/experiments.md). None:\n"
        "data/friction-test-i-synthetic.csv, as `slender experiment friction`. Raises slender.ParseError.");

  using A = calibration::AngleFit;
  py::class_<A>(m, "AngleFit", "The line F_f = μ·F_N through the origin at one cable angle")
      .def_readonly("cable_angle", &A::cable_angle, "Mean θ of the group [rad]")
      .def_readonly("sample_count", &A::sample_count)
      .def_readonly("mu", &A::mu)
      .def_readonly("mu_standard_error", &A::mu_standard_error)
      .def_readonly("r_squared", &A::r_squared)
      .def_readonly("rows", &A::rows)
      .def_readonly("normal_forces", &A::normal_forces, "F_N per sample [N]")
      .def_readonly("friction_forces", &A::friction_forces, "F_f per sample [N]")
      .def_readonly("residuals", &A::residuals, "F_f − μ·F_N per sample [N]");
  using F = calibration::FrictionFit;
  py::class_<F>(m, "FrictionFit", "μ per cable angle and the quadratic μ(ψ) = c0 + c1·ψ + c2·ψ², ψ [rad]")
      .def_readonly("angles", &F::angles, "By increasing cable angle")
      .def_property_readonly("coefficients", [](const F& f) { return f.coefficients(); }, "(c0, c1, c2), ψ in rad")
      .def_property_readonly("standard_errors", &F::standard_errors, "√diag(covariance); zeros for an exact fit")
      .def_readonly("covariance", &F::covariance, "(3, 3) of (c0, c1, c2), ψ in rad")
      .def_property_readonly("coefficients_per_degree", &F::coefficients_per_degree, "(c0, c1, c2) for ψ in °")
      .def_property_readonly("standard_errors_per_degree", &F::standard_errors_per_degree)
      .def_readonly("is_exact_fit", &F::is_exact_fit, "Three angles: the quadratic interpolates them")
      .def_readonly("chi_square", &F::chi_square)
      .def_readonly("degrees_of_freedom", &F::degrees_of_freedom)
      .def_readonly("quadratic_residuals", &F::quadratic_residuals, "μᵢ − μ(ψᵢ) per angle")
      .def_readonly("sample_count", &F::sample_count)
      .def("mu", &F::mu, py::arg("psi"), "μ(ψ), ψ [rad]")
      .def("mu_standard_error", &F::mu_standard_error, py::arg("psi"), "Standard error of μ(ψ), ψ [rad]");
  m.def("fit_friction", &fit_friction, py::arg("cable_angle"), py::arg("weight_force"), py::arg("load_cell_force"),
        py::kw_only(), py::arg("rows") = py::none(), py::arg("source") = "", py::arg("angle_tolerance") = 1e-6,
        "Test i's fit (calibration::fit_friction): per sample θ [rad], W [N], F [N], shape (n,) each; rows name\n"
        "the samples in messages (default 1..n), source the data set. Raises slender.InvalidArgument naming the\n"
        "row for a non-finite value, θ outside (0, π), W or F ≤ 0, an angle with one sample or one weight, or\n"
        "fewer than three angles.");

  py::class_<ExperimentReport>(m, "ExperimentReport",
                               "What one experiment or fit produced: the CLI's table, its JSON and its plots")
      .def_readonly("name", &ExperimentReport::name, "'friction', 'section', 'cc', 'stiffness' or 'fit'")
      .def_readonly("title", &ExperimentReport::title)
      .def_readonly("headline", &ExperimentReport::headline, "One line of the key numbers")
      .def_readonly("text", &ExperimentReport::text, "The human table, as the CLI prints it")
      .def_property_readonly("json", [](const ExperimentReport& r) { return json_to_python(r.json); },
                             "The JSON summary as the CLI's --json (without 'plots' until write_plots()), a dict")
      .def_readonly("plots", &ExperimentReport::plots, "(file name, SVG document) pairs")
      .def_property_readonly(
          "status", [](const ExperimentReport& r) { return std::string(io::to_string(r.status)); },
          "'complete', 'solve failed' or 'refused' (a fitted friction below 0 not written into a robot file)")
      .def_property_readonly("ok", &ExperimentReport::is_complete,
                             "status == 'complete'; False: a solve failed or a request was refused (the CLI exits 1)")
      .def_readonly("message", &ExperimentReport::message, "Why, when not ok")
      .def_readonly("written", &ExperimentReport::written, "Files written besides the plots")
      .def("write_plots", [](ExperimentReport& r, const std::string& dir) { return io::write_plots(r, dir); },
           py::arg("dir"), "Writes the plots into dir (which must exist) and records them in json['plots']")
      .def("__repr__", [](const ExperimentReport& r) {
        return fmt::format("<slender.ExperimentReport {}: {}>", r.name, r.is_complete() ? r.headline : "FAILED: " + r.message);
      });

  constexpr const char* kRig =
      "robot: a robot file (None: the default robot); rig: how the test rig holds it, 'vertical' (bending plane\n"
      "vertical), 'horizontal' (bending plane horizontal, gravity across it) or 'file' (the robot file's base); out_dir: where the report says its plots go (write them with report.write_plots(dir)).\n"
      "Raises slender.ParseError / InvalidArgument for a bad file or value; a failed solve is report.ok False.";
  m.def("experiment_friction", &friction_experiment, py::arg("data") = py::none(), py::kw_only(),
        py::arg("robot") = py::none(), py::arg("write_robot") = py::none(), py::arg("out_dir") = "out/experiments",
        (std::string("Test i as `slender experiment friction`: μ per cable angle and μ(ψ) from a test-i CSV (None:\n"
                     "the synthetic set); write_robot: the robot with the fitted μ(ψ), when the fit is physical.\n") +
         kRig).c_str());
  m.def("experiment_section", &section_experiment, py::arg("measured") = py::none(), py::kw_only(),
        py::arg("steps") = py::none(), py::arg("payload_kg") = units::g_to_kg(paper::kSectionTestPayloadG),
        py::arg("robot") = py::none(), py::arg("rig") = "vertical", py::arg("out_dir") = "out/experiments",
        (std::string("Test ii as `slender experiment section`: one body section bent 0°→90° in `steps` equal steps\n"
                     "(None: 9, or the measured file's), unloaded and with payload_kg on its end disk; measured: a\n"
                     "test-ii CSV to compare with.\n") +
         kRig).c_str());
  m.def("experiment_cc", &cc_experiment, py::arg("measured") = py::none(), py::kw_only(),
        py::arg("radius") = calibration::CcTestOptions{}.radius,
        py::arg("payload_kg") = calibration::CcTestOptions{}.payload_mass, py::arg("robot") = py::none(),
        py::arg("rig") = "vertical", py::arg("out_dir") = "out/experiments",
        (std::string("Test iii as `slender experiment cc`: the C-c shape of radius [m] and straight, with payload_kg\n"
                     "on the tool; measured: a test-iii CSV.\n") +
         kRig).c_str());
  m.def("experiment_stiffness", &stiffness_experiment, py::arg("measured") = py::none(), py::kw_only(),
        py::arg("radius") = calibration::StiffnessTestOptions{}.cc_radius, py::arg("payloads_kg") = py::none(),
        py::arg("robot") = py::none(), py::arg("rig") = "vertical", py::arg("out_dir") = "out/experiments",
        (std::string("Test iv as `slender experiment stiffness`: tool deflection per payload [kg] (None: 0, 45.4,\n"
                     "90.8, 136.2 g), straight and C-c of radius [m], motors holding displacements and tensions;\n"
                     "measured: a test-iv CSV.\n") +
         kRig).c_str());
  m.def("fit", &fit, py::arg("measured"), py::kw_only(), py::arg("params") = "cable_EA,mu,E_backbone",
        py::arg("radius") = calibration::CcTestOptions{}.radius,
        py::arg("max_iterations") = calibration::ParameterFitOptions{}.max_iterations,
        py::arg("write_robot") = py::none(), py::arg("robot") = py::none(), py::arg("rig") = "vertical",
        "`slender fit`: least-squares scales of robot parameters (params: cable_EA, mu, E_backbone, disk_mass, land)\n"
        "from test-ii, -iii, -iv CSV files (told apart by their columns); radius [m] of the C of tests iii and iv;\n"
        "write_robot: the fitted robot when the fit succeeds. The report's json is `slender fit --json`'s.");
}

}  // namespace slender::python
