#include "slender/net/viewer_api.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <utility>

#include <fmt/format.h>

#include "slender/core/error.hpp"
#include "slender/core/units.hpp"
#include "slender/io/configuration_input.hpp"
#include "slender/io/frame_export.hpp"
#include "slender/io/json_output.hpp"
#include "slender/io/statics_input.hpp"
#include "slender/io/statics_output.hpp"
#include "slender/kinematics/configuration.hpp"
#include "slender/kinematics/forward_kinematics.hpp"
#include "slender/planning/work_site.hpp"
#include "slender/statics/solvers.hpp"

namespace slender::net {

namespace {

using nlohmann::json;

json point(const Vector3& p) { return json::array({p.x(), p.y(), p.z()}); }

json frame(const Isometry3& X) {
  const Matrix3 R = X.linear();
  return {{"position_m", point(X.translation())},
          {"rotation", json::array({json::array({R(0, 0), R(0, 1), R(0, 2)}), json::array({R(1, 0), R(1, 1), R(1, 2)}),
                                    json::array({R(2, 0), R(2, 1), R(2, 2)})})}};
}

// A limit as JSON: null when there is none (±inf).
json limit(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// The disks, the cables' polylines through their holes and the tool, of frames X_WD (and X_WT).
json shape_of(const model::RobotModel& model, const std::vector<Isometry3>& X_WD, const Isometry3& X_WT,
              bool with_cables = true) {
  json disks = json::array();
  for (size_t i = 0; i < X_WD.size(); ++i) {
    // Disk 0 is the base disk (section 1's), disk i + 1 the distal disk of joint i.
    const int section = i == 0 ? 0 : model.joints()[std::min(i - 1, model.joints().size() - 1)].section;
    json d = frame(X_WD[i]);
    d["section"] = section + 1;
    d["radius_m"] = 0.5 * model.sections()[section].disk.outer_diameter;
    disks.push_back(d);
  }
  json cables = json::array();
  for (const auto& c : model.cables()) {
    if (!with_cables) break;
    json points = json::array();
    for (size_t p = 0; p < c.pieces.size(); ++p) {
      const auto& piece = c.pieces[p];
      const Vector3 h(piece.hole_xy.x(), piece.hole_xy.y(), 0.0);
      if (p == 0) points.push_back(point(X_WD[piece.joint] * h));
      points.push_back(point(X_WD[piece.joint + 1] * h));
    }
    cables.push_back({{"name", c.name}, {"section", c.section + 1}, {"points_m", points}});
  }
  return {{"disks", disks}, {"cables", cables}, {"tool", frame(X_WT)}};
}

// The request's sections_deg (a list: a number per 1-DoF section, [bend, direction] per 2-DoF one,
// or the CLI's text "90,-5.6,...,5.6:270") as the CLI's text, which io::parse_sections_deg reads.
std::string sections_text(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (!v.is_array()) throw RequestError("sections_deg", "expected a list of angles [deg] or the CLI's text");
  std::string text;
  for (size_t i = 0; i < v.size(); ++i) {
    const auto& item = v[i];
    const std::string field = fmt::format("sections_deg[{}]", i);
    std::string one;
    if (item.is_number()) {
      one = fmt::format("{:.17g}", item.get<double>());
    } else if (item.is_array() && item.size() == 2 && item[0].is_number() && item[1].is_number()) {
      one = fmt::format("{:.17g}:{:.17g}", item[0].get<double>(), item[1].get<double>());
    } else {
      throw RequestError(field, "expected an angle [deg] or [bend, direction] [deg]");
    }
    text += (i ? "," : "") + one;
  }
  return text;
}

// Numbers to 1e-6 (a micrometre; a millionth of a rotation's entry): what a page draws, at half the size.
void round_for_display(json& j) {
  if (j.is_number_float()) j = std::round(j.get<double>() * 1e6) / 1e6;
  else if (j.is_structured()) for (auto& v : j) round_for_display(v);
}

ApiResponse error(int status, const std::string& field, const std::string& message) {
  return {status, {{"error", message}, {"field", field}}};
}

}  // namespace

// The patch's surface as drawn: a grid this many points a side.
constexpr int kPatchSurface = 9;

ViewerApi::ViewerApi(model::RobotModel model, planning::Scene scene, json plan, std::string plan_name)
    : model_(std::move(model)), scene_(std::move(scene)), plan_(std::move(plan)), plan_name_(std::move(plan_name)) {
  patch_options_.offset = scene_.repair_patch.circumferential_offset;
}

void ViewerApi::set_work_site(const planning::WorkSite& site, const planning::PatchOptions& options) {
  site_ = site;
  patch_options_ = options;
  patch_options_.progress = nullptr;
}

json ViewerApi::robot() const {
  json j;
  j["schema"] = "slender.viewer-robot/1";
  j["robot"] = io::robot_to_json(model_);
  json sections = json::array();
  for (int s = 0; s < model_.section_count(); ++s) {
    const auto& sec = model_.sections()[s];
    const auto& joint = model_.joints()[sec.first_joint];
    // The sliders' bounds: every joint of the even split at its interlock.
    json e = {{"section", s + 1},
              {"dof", sec.dof},
              {"joint_count", sec.joint_count},
              {"length_m", sec.length},
              {"disk_diameter_m", sec.disk.outer_diameter},
              {"theta_min_deg", sec.dof == 2 ? json(0.0) : limit(sec.joint_count * units::rad_to_deg(joint.lower))},
              {"theta_max_deg", limit(sec.joint_count * units::rad_to_deg(joint.upper))}};
    sections.push_back(e);
  }
  j["sections"] = sections;
  json cables = json::array();
  for (const auto& c : model_.cables())
    cables.push_back({{"name", c.name}, {"section", c.section + 1}, {"rated_load_n", c.rated_load},
                      {"pretension_n", c.pretension}});
  j["cables"] = cables;
  const auto cc = kinematics::cc_configuration_error(model_, paper::kCcRadius);
  if (!cc) {
    json shape = json::array();
    for (const auto& b : kinematics::cc_configuration(model_, paper::kCcRadius)) shape.push_back(json::array({units::rad_to_deg(b.theta), units::rad_to_deg(b.phi)}));
    j["cc_sections_deg"] = shape;
  }
  j["straight"] = shape(VectorX::Zero(model_.coordinate_count()));
  return j;
}

json ViewerApi::scene() const {
  const auto& c = scene_.combustor;
  const auto& p = scene_.port;
  json j;
  j["schema"] = "slender.viewer-scene/1";
  j["name"] = scene_.name;
  j["combustor"] = {{"axis_point_m", point(c.axis_point_W)}, {"axis_direction", point(c.axis_direction_W)},
                    {"inner_radius_m", c.inner_radius()}, {"outer_radius_m", c.outer_radius()},
                    {"axial_depth_m", c.axial_depth}};
  j["port"] = {{"entry_m", point(p.entry_W)}, {"direction", point(p.direction_W)}, {"diameter_m", p.diameter},
               {"length_m", p.length}, {"inner_end_m", point(p.inner_end_W())}};
  j["feed_tube"] = {{"diameter_m", scene_.feed.tube_diameter}, {"travel_m", scene_.feed.travel}};
  json patch = {{"circumferential_offset_m", patch_options_.offset}, {"placed", site_.has_value()}};
  if (site_) {
    // Every point is the library's own: planning::patch_targets (liner_patch about the work site's
    // tool and heading) with the patch's size and offset, at 1, 2, the map's and kPatchSurface
    // points a side: its centre, its corners, the reach map's grid and a finer grid to draw it by.
    const auto targets = [&](int n) {
      planning::PatchOptions o = patch_options_;
      o.points = n;
      o.progress = nullptr;
      return planning::patch_targets(scene_, *site_, o);
    };
    const auto points_of = [&](const std::vector<planning::ReachTarget>& ts) {
      json a = json::array();
      for (const auto& t : ts) a.push_back(point(t.point_W));
      return a;
    };
    const auto centre = targets(1).front();
    patch["size_m"] = patch_options_.size;
    patch["points_per_side"] = patch_options_.points;
    patch["work_site"] = {{"feed_m", site_->feed}, {"tool_m", point(site_->p_WT)}, {"heading", point(site_->heading_W)}};
    patch["centre_m"] = point(centre.point_W);
    patch["normal"] = point(centre.normal_W);
    patch["corners_m"] = points_of(targets(2));
    patch["points_m"] = points_of(targets(patch_options_.points));
    patch["surface_points_per_side"] = kPatchSurface;
    patch["surface_m"] = points_of(targets(kPatchSurface));
  }
  j["repair_patch"] = patch;
  json obstacles = json::array();
  for (const auto& o : scene_.obstacles) {
    json ob = {{"name", o.name}};
    switch (o.kind) {
      case planning::ObstacleKind::Cylinder:
        ob.update({{"kind", "cylinder"}, {"point_m", point(o.point_W)}, {"point2_m", point(o.point2_W)},
                   {"radius_m", o.radius}});
        break;
      case planning::ObstacleKind::Plane:
        ob.update({{"kind", "plane"}, {"point_m", point(o.point_W)}, {"normal", point(o.normal_W)}});
        break;
      case planning::ObstacleKind::Box: {
        const Matrix3& R = o.R_WB;
        ob.update({{"kind", "box"}, {"point_m", point(o.point_W)}, {"half_extents_m", point(o.half_extents)},
                   {"rotation", json::array({json::array({R(0, 0), R(0, 1), R(0, 2)}),
                                             json::array({R(1, 0), R(1, 1), R(1, 2)}),
                                             json::array({R(2, 0), R(2, 1), R(2, 2)})})}});
        break;
      }
    }
    obstacles.push_back(ob);
  }
  j["obstacles"] = obstacles;
  return j;
}

json ViewerApi::shape(const VectorX& q) const {
  auto kin = kinematics::forward(model_, q);
  // Drawn with the base disk at the port's inner end (the feed at zero), so that the scene is around it.
  const Isometry3 rebase(Eigen::Translation3d(scene_.port.inner_end_W() - model_.X_WB().translation()));
  for (auto& X : kin.X_WD) X = rebase * X;
  return shape_of(model_, kin.X_WD, rebase * kin.X_WT);
}

json ViewerApi::inverse(const json& request) const {
  if (!request.is_object()) throw RequestError("body", "expected a JSON object");
  for (const auto& [key, value] : request.items())
    if (key != "sections_deg" && key != "payload_g" && key != "friction")
      throw RequestError(key, "not a field of the request (sections_deg, payload_g, friction)");
  if (!request.contains("sections_deg")) throw RequestError("sections_deg", "missing");
  statics::Load load;
  if (request.contains("payload_g")) {
    const auto& g = request["payload_g"];
    if (!g.is_number() || !std::isfinite(g.get<double>()) || g.get<double>() < 0)
      throw RequestError("payload_g", "expected a number ≥ 0 [g]");
    load.payload_mass = units::g_to_kg(g.get<double>());
  }
  std::string friction = "pull";
  if (request.contains("friction")) {
    if (!request["friction"].is_string()) throw RequestError("friction", "expected text: pull, release, none or a list");
    friction = request["friction"].get<std::string>();
  }
  // As `slender statics inverse` does it: the configuration's even split (which refuses a shape
  // beyond an interlock with the CLI's message), its sections, the friction, the solve.
  const std::string text = sections_text(request["sections_deg"]);
  VectorX q;
  try {
    q = kinematics::joints_from_sections(model_, io::parse_sections_deg(model_, text, "sections_deg"));
  } catch (const Error& e) {
    throw RequestError("sections_deg", e.what());
  }
  std::vector<statics::FrictionDirection> directions;
  try {
    directions = io::parse_friction_directions(model_, friction);
  } catch (const Error& e) {
    throw RequestError("friction", e.what());
  }
  const auto configuration = kinematics::sections_from_joints(model_, q);
  const auto r = statics::solve_inverse(model_, configuration, load, directions, statics::Options{});
  json j;
  j["schema"] = "slender.viewer-statics/1";
  j["statics"] = io::statics_to_json(model_, r, directions);
  json over = json::array();
  for (int k = 0; k < model_.cable_count(); ++k)
    if (r.tensions.size() == model_.cable_count() && r.tensions[k] > model_.cables()[k].rated_load)
      over.push_back(model_.cables()[k].name);
  j["over_rated_load"] = over;
  j["ok"] = r.status == statics::Status::Converged && over.empty();
  if (!r.is_converged()) j["message"] = std::string(r.is_converged() ? "" : "NOT A RESULT: ") + r.brief_report();
  // The loaded arm (the statics' joint split) when there is one, else the even split.
  j["shape"] = shape(r.joint_angles.size() == q.size() && r.is_converged() ? r.joint_angles : q);
  j["even_split"] = shape(q);
  return j;
}

json ViewerApi::plan_frames(const json& plan, const std::string& name, int max_steps, bool with_cables) const {
  std::vector<io::PlanStepFrames> planned;
  try {
    planned = io::plan_frames_from_json(model_, plan, name, false, true);
  } catch (const Error& e) {
    throw RequestError("plan", e.what());
  }
  std::vector<io::PlanStepFrames> loaded;
  try {
    loaded = io::plan_frames_from_json(model_, plan, name, true, true);
  } catch (const Error&) {
    // A plan without statics: the planned shape alone.
  }
  json steps = json::array();
  size_t next_loaded = 0;
  const auto& details = plan["step_details"];
  const size_t stride = max_steps > 0 ? (planned.size() + max_steps - 1) / max_steps : 1;
  for (size_t i = 0; i < planned.size(); ++i) {
    if (i % stride != 0 && i + 1 != planned.size()) continue;
    const auto& f = planned[i];
    std::vector<Isometry3> disks(f.frames.begin(), f.frames.end() - 1);
    json step = {{"step", f.step}, {"feed_m", f.feed}, {"planned", shape_of(model_, disks, f.frames.back(), with_cables)}};
    if (i < details.size() && details[i].is_object()) {
      if (details[i].contains("clearance")) step["clearance"] = details[i]["clearance"];
      if (details[i].contains("cables") && with_cables) step["cables"] = details[i]["cables"];
    }
    while (next_loaded < loaded.size() && loaded[next_loaded].step < f.step) ++next_loaded;
    if (next_loaded < loaded.size() && loaded[next_loaded].step == f.step) {
      const auto& l = loaded[next_loaded];
      std::vector<Isometry3> ld(l.frames.begin(), l.frames.end() - 1);
      step["loaded"] = shape_of(model_, ld, l.frames.back(), false);  // beside the planned arm: its disks
    }
    round_for_display(step["planned"]);
    if (step.contains("loaded")) round_for_display(step["loaded"]);
    steps.push_back(step);
  }
  json j;
  j["schema"] = "slender.viewer-plan/1";
  j["name"] = name;
  j["motion"] = plan.value("motion", std::string("insertion"));
  j["steps"] = steps;
  return j;
}

// The steps of a plan that the page plays: about as many as it shows in a few seconds.
constexpr int kPlanSteps = 150;

ApiResponse ViewerApi::handle(std::string_view method, std::string_view path, std::string_view query,
                              std::string_view body) const {
  try {
    const bool get = method == "GET", post = method == "POST";
    auto parse_body = [&]() {
      json j = json::parse(body.begin(), body.end(), nullptr, false);
      if (j.is_discarded()) throw RequestError("body", "not JSON");
      return j;
    };
    if (path == "/api/robot") {
      if (!get) return error(405, "method", "GET only");
      return {200, robot()};
    }
    if (path == "/api/scene") {
      if (!get) return error(405, "method", "GET only");
      return {200, scene()};
    }
    if (path == "/api/statics/inverse") {
      if (!post) return error(405, "method", "POST only");
      return {200, inverse(parse_body())};
    }
    if (path == "/api/plan") {
      if (get) {
        if (plan_.is_null()) return {200, {{"schema", "slender.viewer-plan/1"}, {"name", nullptr}, {"steps", json::array()}}};
        return {200, plan_frames(plan_, plan_name_, kPlanSteps)};
      }
      if (post) return {200, plan_frames(parse_body(), "the posted plan", kPlanSteps)};
      return error(405, "method", "GET or POST only");
    }
    (void)query;
    return error(404, "path", fmt::format("no such API path: {}", path));
  } catch (const RequestError& e) {
    return error(400, e.field(), e.message());
  } catch (const Error& e) {
    return error(400, "body", e.what());
  } catch (const std::exception& e) {
    // A value of the wrong kind deep in a document (nlohmann's type_error) and the like.
    return error(400, "body", e.what());
  }
}

}  // namespace slender::net
