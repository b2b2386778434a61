#include "slender/io/frame_export.hpp"

#include <cmath>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "slender/core/error.hpp"
#include "slender/io/json_output.hpp"
#include "slender/kinematics/forward_kinematics.hpp"
#include "io/detail/json_read.hpp"

namespace slender::io {

using namespace detail;  // reading JSON back, io/detail/json_read.hpp

namespace {

// The header's 16 names and one frame's row, column by column.
std::string n16_header() {
  std::string out;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out += fmt::format("{}g{}{}", c + r == 0 ? "" : ",", r + 1, c + 1);
  return out;
}

std::string n16_row(const Isometry3& X) {
  const Eigen::Matrix4d g = X.matrix();
  std::string out;
  for (int k = 0; k < 16; ++k) out += fmt::format("{}{:.17g}", k == 0 ? "" : ",", g(k % 4, k / 4) + 0.0);
  return out;
}

}  // namespace

std::string frames_n16_csv(const std::vector<Isometry3>& frames) {
  std::string out = n16_header() + "\n";
  for (const auto& X : frames) out += n16_row(X) + "\n";
  return out;
}

namespace {

// A transform written by transform_to_json: position_m and the rotation's rows.
Isometry3 transform_at(const nlohmann::json& j, const char* key, const std::string& path, const std::string& where) {
  if (!j.contains(key) || !j[key].is_object())
    throw ParseError(path, 0, where, "missing: write the plan with this version's `slender navigate --out`");
  const auto& t = j[key];
  Isometry3 X = Isometry3::Identity();
  X.translation() = numbers_at(t, "position_m", 3, path, where + ".position_m", "missing");
  if (!t.contains("rotation") || !t["rotation"].is_array() || t["rotation"].size() != 3)
    throw ParseError(path, 0, where + ".rotation", "expected three rows of three numbers");
  for (int r = 0; r < 3; ++r)
    X.linear().row(r) = numbers_of(t["rotation"][r], 3, path, fmt::format("{}.rotation[{}]", where, r)).transpose();
  return X;
}

}  // namespace

VectorX joint_angles_from_result_file(const model::RobotModel& model, const std::string& path) {
  const nlohmann::json j = read_json_file(path, "statics result");
  check_robot(model, j, path, "result");
  return numbers_at(j, "joint_angles_rad", model.coordinate_count(), path, "joint_angles_rad",
                    "missing: write the result with `slender statics … --json`");
}

std::vector<PlanStepFrames> plan_frames_from_file(const model::RobotModel& model, const std::string& path, bool loaded,
                                                  bool with_tool, int step) {
  return plan_frames_from_json(model, read_json_file(path, "plan"), path, loaded, with_tool, step);
}

std::vector<PlanStepFrames> plan_frames_from_json(const model::RobotModel& model, const nlohmann::json& j,
                                                  const std::string& path, bool loaded, bool with_tool, int step) {
  if (!j.is_object()) throw ParseError(path, 0, "", "expected a plan (a JSON object with step_details)");
  check_robot(model, j, path, "plan");
  if (!j.contains("step_details") || !j["step_details"].is_array())
    throw ParseError(path, 0, "step_details", "missing: the plan written by `slender navigate --out DIR` (DIR/insertion.json)");
  const char* key = loaded ? "statics_joint_angles_rad" : "joint_angles_rad";
  std::vector<PlanStepFrames> out;
  const auto& steps = j["step_details"];
  for (size_t i = 0; i < steps.size(); ++i) {
    const auto& s = steps[i];
    const std::string where = fmt::format("step_details[{}]", i);
    if (!s.contains("step") || !s["step"].is_number_integer()) throw ParseError(path, 0, where + ".step", "missing");
    const int index = s["step"].get<int>();
    if (step >= 0 && index != step) continue;
    if (loaded && !s.contains(key)) {
      if (step >= 0) throw ParseError(path, 0, where, fmt::format("step {} has no statics (--loaded)", index));
      continue;  // a step between statics solves: no loaded shape of its own
    }
    const VectorX q = numbers_at(s, key, model.coordinate_count(), path, where + "." + key, "missing");
    const Isometry3 X_WB = transform_at(s, "X_WB", path, where + ".X_WB");
    // The frames at the step's base: the robot's chain moved from its own base to the step's.
    const Isometry3 rebase = X_WB * model.X_WB().inverse();
    const auto kin = kinematics::forward(model, q);
    PlanStepFrames f{index, s.value("feed_m", 0.0), q, {}};
    for (const auto& X : kin.X_WD) f.frames.push_back(rebase * X);
    if (with_tool) f.frames.push_back(rebase * kin.X_WT);
    out.push_back(std::move(f));
  }
  if (step >= 0 && out.empty()) throw ParseError(path, 0, "step_details", fmt::format("the plan has no step {}", step));
  if (out.empty()) throw ParseError(path, 0, "step_details", loaded ? "no step with statics" : "no steps");
  return out;
}

std::string plan_frames_csv(const std::vector<PlanStepFrames>& steps) {
  std::string out = "step," + n16_header() + "\n";
  for (const auto& s : steps)
    for (const auto& X : s.frames) out += fmt::format("{},{}\n", s.step, n16_row(X));
  return out;
}

nlohmann::json plan_frames_to_json(const model::RobotModel& model, const std::vector<PlanStepFrames>& steps, bool loaded,
                                   bool with_tool) {
  nlohmann::json j;
  j["schema"] = "slender.export-plan-frames/1";
  j["robot"] = model.description().name;
  j["layout"] = "per step: n x 16, each 4x4 frame in W flattened column by column, metres";
  j["shape"] = loaded ? "loaded (the statics' joint angles)" : "planned (the even split)";
  j["with_tool"] = with_tool;
  j["steps"] = nlohmann::json::array();
  for (const auto& s : steps) {
    nlohmann::json f = frames_to_json(model, s.joint_angles, s.frames, with_tool);
    nlohmann::json step = {{"step", s.step}, {"feed_m", s.feed}, {"joint_angles_rad", f["joint_angles_rad"]},
                           {"frames", f["frames"]}};
    j["steps"].push_back(step);
  }
  return j;
}

nlohmann::json frames_to_json(const model::RobotModel& model, const VectorX& q, const std::vector<Isometry3>& frames,
                              bool with_tool) {
  nlohmann::json j;
  j["schema"] = "slender.export-frames/1";
  j["robot"] = model.description().name;
  j["layout"] = "n x 16, each 4x4 frame in W flattened column by column, metres";
  j["rows"] = frames.size();
  j["with_tool"] = with_tool;
  j["joint_angles_rad"] = vector_to_json(q);
  j["frames"] = nlohmann::json::array();
  for (const auto& X : frames) {
    const Eigen::Matrix4d g = X.matrix();
    j["frames"].push_back(std::vector<double>(g.data(), g.data() + 16));
  }
  return j;
}

FramesExport configuration_frames_export(const model::RobotModel& model, const VectorX& q, bool with_tool) {
  const auto kin = kinematics::forward(model, q);
  std::vector<Isometry3> frames = kin.X_WD;
  if (with_tool) frames.push_back(kin.X_WT);
  const std::string what = fmt::format("{} frames × 16", frames.size());
  return {frames_n16_csv(frames),
          {fmt::format("slender disk frames of {}{}, n x 16: each 4x4 frame in W column by column, metres",
                       model.description().name, with_tool ? " and its tool frame (last row)" : ""),
           false, false, {}},
          frames_to_json(model, q, frames, with_tool), what};
}

FramesExport plan_frames_export(const model::RobotModel& model, const std::string& path, bool loaded, bool with_tool,
                                int step) {
  const auto steps = plan_frames_from_file(model, path, loaded, with_tool, step);
  const std::string shape = loaded ? "the statics' loaded shape" : "the planned shape";
  CsvMetadata m{fmt::format("slender disk frames of {} over the plan {}, {}: each 4x4 frame in W column by column, "
                            "metres{}",
                            model.description().name, path, shape, step >= 0 ? "" : ", a block per step"),
                false, false, {}};
  return {step >= 0 ? frames_n16_csv(steps.front().frames) : plan_frames_csv(steps), m,
          plan_frames_to_json(model, steps, loaded, with_tool),
          fmt::format("{} step(s) × {} frames × 16", steps.size(), steps.front().frames.size())};
}

}  // namespace slender::io
