#pragma once
/// The viewer's JSON API (docs/viewer.md), without a socket: one request (method, path, body) in,
/// one response (HTTP status, JSON body) out. `slender view` puts it behind cpp-httplib on
/// loopback; the tests and the benchmark call it directly. Every answer comes from the same
/// library calls as the CLI's commands (io::parse_sections_deg, kinematics::joints_from_sections,
/// statics::solve_inverse, io::statics_to_json, io::plan_frames_from_json): the page does no
/// physics. A malformed request is a 400 whose JSON names the field; nothing a client sends
/// throws out of handle().
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include <nlohmann/json.hpp>

#include "slender/core/error.hpp"
#include "slender/model/robot_model.hpp"
#include "slender/planning/scene.hpp"
#include "slender/planning/work_site.hpp"

namespace slender::net {

/// An HTTP answer: status (200, 400, 404, 405, 500) and its JSON body.
struct ApiResponse {
  int status = 200;
  nlohmann::json body;
};

/// A request the API refuses: the field it names ("sections_deg[3]", "payload_g", "body") and why.
class RequestError : public InvalidArgument {
 public:
  RequestError(std::string field, std::string message)
      : InvalidArgument(message), field_(std::move(field)), message_(std::move(message)) {}
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }

 private:
  std::string field_;
  std::string message_;
};

class ViewerApi {
 public:
  /// `plan`: a plan document (slender.plan/1, what `navigate --out` and `mission --out` write) that
  /// GET /api/plan serves, or null for none; `plan_name` says where it came from.
  ViewerApi(model::RobotModel model, planning::Scene scene, nlohmann::json plan = nullptr, std::string plan_name = {});

  /// Routes one request:
  ///   GET  /api/robot             the robot and the sliders' bounds
  ///   GET  /api/scene             the combustor's liners, the port, the feed tube, the repair patch
  ///   POST /api/statics/inverse   {"sections_deg": [...], "payload_g": g, "friction": "pull"}
  ///   GET  /api/plan              the plan given to `slender view --plan`, as shapes per step
  ///   POST /api/plan              a plan document in the body, as shapes per step
  /// (a plan's shapes: at most about 150 of its steps, every k-th and the last, to the micrometre).
  /// Never throws: a bad request is 400 {"error", "field"}; an unknown path 404; a wrong method 405.
  ApiResponse handle(std::string_view method, std::string_view path, std::string_view query,
                     std::string_view body) const;

  /// Places the repair patch: GET /api/scene then serves its centre, corners, grid and surface
  /// points, all planning::patch_targets(scene, site, …) of the work site (the body at full
  /// insertion, planning::work_site) with `options`' size, grid and offset. Without it the scene
  /// gives the patch's offset alone.
  void set_work_site(const planning::WorkSite& site, const planning::PatchOptions& options);

  nlohmann::json robot() const;
  /// The scene in W: liners, port, feed tube, the repair patch (placed when set_work_site() was
  /// called) and the obstacles with their kind and geometry.
  nlohmann::json scene() const;
  /// The inverse statics of a request body; @throws RequestError.
  nlohmann::json inverse(const nlohmann::json& request) const;
  /// Frames per step (planned and loaded) of a plan document: every step, or with `max_steps` > 0
  /// every k-th and the last so that at most about that many are left; without `with_cables` the
  /// disks and the tool alone (the mission's report). The loaded arm has its disks only; the
  /// shapes' numbers are rounded to 1e-6 (µm). @throws RequestError.
  nlohmann::json plan_frames(const nlohmann::json& plan, const std::string& name, int max_steps = 0,
                             bool with_cables = true) const;
  /// The disks, cables and tool of joint coordinates q [rad], drawn with the base disk at the
  /// port's inner end (the feed at zero).
  nlohmann::json shape(const VectorX& q) const;

  const model::RobotModel& model() const { return model_; }

 private:
  model::RobotModel model_;
  planning::Scene scene_;
  nlohmann::json plan_;
  std::string plan_name_;
  std::optional<planning::WorkSite> site_;
  planning::PatchOptions patch_options_;
};

}  // namespace slender::net
