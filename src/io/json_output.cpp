#include "slender/io/json_output.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "io/detail/robot_schema.hpp"
#include "slender/core/error.hpp"
#include "slender/io/robot_output.hpp"
#include "slender/kinematics/configuration.hpp"

namespace slender::io {

namespace {
nlohmann::json vec3(const Vector3& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::json limit(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
const char* axis_name(model::JointAxis a) {
  switch (a) {
    case model::JointAxis::X: return "x";
    case model::JointAxis::Y: return "y";
    case model::JointAxis::XY: return "xy";
  }
  return "?";
}
/// The robot file's keys in SI (length_mm → length_m, phase_deg → phase_rad), from the schema.
class JsonWriter {
 public:
  nlohmann::json object = nlohmann::json::object();

  void text(const char* key, std::string& v, bool, const char*) { object[key] = v; }
  void number(const char* key, double& v, const detail::Unit&, const detail::Range&, const char*, detail::Check) {
    object[detail::si_key(key)] = v;
  }
  void integer(const char* key, int& v, const detail::IntRange&, const char*) { object[key] = v; }
  void index(const char* key, int& zero_based, const char*) { object[key] = zero_based + 1; }
  void vector3(const char* key, Vector3& v, const detail::Unit&, const detail::Range&, const char*) {
    object[detail::si_key(key)] = vec3(v);
  }
  template <class E>
  void choice(const char* key, E& v, const std::vector<detail::Choice<E>>& choices, const char*) {
    for (const auto& choice : choices)
      if (choice.value == v) object[key] = choice.word;
  }
  void optional_number(const char* key, bool applies, double& v, double, const detail::Unit& unit,
                       const detail::Range& range, const char* meaning) {
    if (applies) number(key, v, unit, range, meaning, detail::Check::Reader);
  }
  template <class E>
  void optional_choice(const char* key, bool applies, E& v, E, const std::vector<detail::Choice<E>>& choices,
                       const char* meaning) {
    if (applies) choice(key, v, choices, meaning);
  }
  template <class F>
  void map(const char* key, bool applies, F&& visit, const char*) {
    if (!applies) return;
    JsonWriter sub;
    visit(sub);
    object[detail::si_key(key)] = sub.object;
  }
  template <class F>
  void optional_map(const char* key, bool applies, bool& present, F&& visit, const char* meaning) {
    if (present) map(key, applies, visit, meaning);
  }
  template <class F>
  void either(const char* key, double& v, const detail::Unit& unit, const detail::Range& range, const char* meaning,
              const char*, const detail::Unit&, const detail::Range&, const char*, F&&) {
    number(key, v, unit, range, meaning, detail::Check::Reader);
  }
  template <class T, class F>
  void map_of(const char* key, std::map<std::string, T>& m, F&& visit, const char*) {
    nlohmann::json out = nlohmann::json::object();
    for (auto& [name, value] : m) {
      JsonWriter inner;
      visit(inner, value);
      out[name] = inner.object;
    }
    object[key] = out;
  }
};

/// The description as the robot file's keys in SI (the flat form: every section and cable spelled out).
nlohmann::json description_to_json(model::RobotDescription d) {
  JsonWriter top;
  top.object["format_version"] = d.format_version;
  detail::FrictionText friction{detail::PsiUnit::Rad,
                                Vector3(d.friction.coefficients[0], d.friction.coefficients[1], d.friction.coefficients[2])};
  detail::visit_top(top, d, friction);
  nlohmann::json sections = nlohmann::json::array();
  for (auto& s : d.sections) {
    JsonWriter w;
    w.object["stage"] = s.stage;
    detail::visit_section_keys(w, s);
    sections.push_back(w.object);
  }
  nlohmann::json cables = nlohmann::json::array();
  for (auto& c : d.cables) {
    JsonWriter w;
    detail::visit_cable_own(w, c);
    detail::visit_cable_properties(w, c);
    cables.push_back(w.object);
  }
  top.object["sections"] = sections;
  top.object["cables"] = cables;
  return top.object;
}

}  // namespace

Vector3 rotation_to_xyz(const Matrix3& R) {
  // R = Rx(a)Ry(b)Rz(c): R(0,2) = sin b, R(1,2) = −sin a cos b, R(2,2) = cos a cos b,
  // R(0,1) = −cos b sin c, R(0,0) = cos b cos c.
  const double b = std::asin(std::clamp(R(0, 2), -1.0, 1.0));
  double a, c;
  if (std::abs(R(0, 2)) < 1.0 - 1e-12) {
    a = std::atan2(-R(1, 2), R(2, 2));
    c = std::atan2(-R(0, 1), R(0, 0));
  } else {  // gimbal lock: put all of the remaining rotation in a
    a = std::atan2(R(2, 1), R(1, 1));
    c = 0.0;
  }
  return {a, b, c};
}

nlohmann::json transform_to_json(const Isometry3& X) {
  nlohmann::json rot = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) rot.push_back({X.linear()(r, 0), X.linear()(r, 1), X.linear()(r, 2)});
  return {{"position_m", vec3(X.translation())}, {"rotation", rot}, {"rpy_xyz_rad", vec3(rotation_to_xyz(X.linear()))}};
}

nlohmann::json vector_to_json(const VectorX& v) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

nlohmann::json parse_json(std::istream& in, const std::string& file) {
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw ParseError(file, 0, "", fmt::format("not JSON: {}", e.what()));
  }
}

void add_coordinate_names(nlohmann::json& j, const model::RobotModel& model, const char* key) {
  if (kinematics::has_multi_coordinate_joints(model)) j[key] = kinematics::coordinate_names(model);
}

nlohmann::json configuration_to_json(const model::RobotModel& model, const VectorX& q) {
  const auto c = kinematics::sections_from_joints(model, q);
  nlohmann::json a = nlohmann::json::array();
  for (int s = 0; s < model.section_count(); ++s) {
    nlohmann::json e = {{"section", s + 1}, {"dof", model.sections()[s].dof}, {"theta_rad", c[s].theta}};
    if (model.sections()[s].dof == 2) e["phi_rad"] = c[s].phi;
    if (kinematics::section_twists(model, s)) e["twist_rad"] = kinematics::section_twist(model, q, s);
    a.push_back(e);
  }
  return a;
}

nlohmann::json robot_to_json(const model::RobotModel& model) {
  const auto& d = model.description();
  nlohmann::json j;
  j["schema"] = "slender.robot/1";
  j["name"] = d.name;
  j["units"] = "SI (m, rad, kg, N, N·m)";
  j["total_length_m"] = model.total_length();
  j["coordinate_count"] = model.coordinate_count();
  j["dof"] = model.dof();
  j["gravity_W_m_s2"] = vec3(d.gravity_W);
  j["X_WB"] = transform_to_json(model.X_WB());
  j["X_LT"] = transform_to_json(model.X_LT());
  j["tool_mass_kg"] = d.tool_mass;
  j["friction"] = {{"law", "mu = c0 + c1*psi + c2*psi^2, psi [rad]"},
                   {"coefficients", {d.friction.coefficients[0], d.friction.coefficients[1], d.friction.coefficients[2]}}};
  nlohmann::json sections = nlohmann::json::array();
  for (const auto& s : model.sections())
    sections.push_back({{"section", std::stoi(s.name)}, {"stage", s.stage}, {"joint_kind", model::to_string(s.kind)},
                        {"first_joint", s.first_joint}, {"joint_count", s.joint_count}, {"dof", s.dof},
                        {"length_m", s.length}, {"disk", {{"outer_diameter_m", s.disk.outer_diameter},
                                                          {"inner_diameter_m", s.disk.inner_diameter},
                                                          {"thickness_m", s.disk.thickness},
                                                          {"mass_kg", s.disk.mass}}}});
  j["sections"] = sections;
  nlohmann::json joints = nlohmann::json::array();
  for (int i = 0; i < model.joint_count(); ++i) {
    const auto& jt = model.joints()[i];
    joints.push_back({{"joint", i}, {"section", jt.section + 1}, {"index_in_section", jt.index_in_section + 1},
                      {"axis", axis_name(jt.axis)}, {"coordinate", jt.coordinate}, {"dof", jt.dof},
                      {"segment_length_m", jt.segment_length}, {"stiffness_nm_per_rad", jt.stiffness},
                      {"lower_rad", limit(jt.lower)}, {"upper_rad", limit(jt.upper)},
                      {"face_slope_positive_rad", jt.face_slope_positive},
                      {"face_slope_negative_rad", jt.face_slope_negative}, {"disk_mass_kg", jt.disk_mass}});
    if (jt.dof > 1) {
      nlohmann::json kinds = nlohmann::json::array();
      for (int k = 0; k < jt.dof; ++k) kinds.push_back(model::to_string(jt.coordinate_kind(k)));
      joints.back()["coordinates"] = kinds;
    }
    if (jt.twists) joints.back()["torsional_stiffness_nm_per_rad"] = jt.torsional_stiffness;
  }
  j["joints"] = joints;
  add_coordinate_names(j, model);
  nlohmann::json cables = nlohmann::json::array();
  for (const auto& c : model.cables()) {
    nlohmann::json pieces = nlohmann::json::array();
    for (const auto& p : c.pieces)
      pieces.push_back({{"joint", p.joint}, {"hole_xy_m", {p.hole_xy.x(), p.hole_xy.y()}}, {"lever_m", p.lever},
                        {"face_slope_rad", p.face_slope}, {"rest_gap_m", p.rest_gap}, {"rest_length_m", p.rest_length}});
    cables.push_back({{"name", c.name}, {"section", c.section + 1}, {"anchor_joint", c.anchor_joint},
                      {"diameter_m", c.diameter}, {"hole_diameter_m", c.hole_diameter},
                      {"axial_stiffness_n", c.axial_stiffness}, {"breaking_load_n", c.breaking_load},
                      {"rated_load_n", c.rated_load}, {"pretension_n", c.pretension},
                      {"outside_length_m", c.outside_length}, {"pieces", pieces}});
  }
  j["cables"] = cables;
  j["layout_stiffness"] = layout_stiffness_to_json(model);
  j["description"] = description_to_json(d);
  return j;
}

}  // namespace slender::io
