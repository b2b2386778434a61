#include "slender/io/frame_export.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "slender/core/error.hpp"
#include "slender/io/json_output.hpp"

namespace slender::io {

std::string frames_n16_csv(const std::vector<Isometry3>& frames) {
  std::ostringstream out;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out << (c + r == 0 ? "" : ",") << "g" << r + 1 << c + 1;
  out << "\n";
  for (const auto& X : frames) {
    const Eigen::Matrix4d g = X.matrix();
    for (int k = 0; k < 16; ++k) out << (k == 0 ? "" : ",") << fmt::format("{:.17g}", g(k % 4, k / 4) + 0.0);
    out << "\n";
  }
  return out.str();
}

VectorX joint_angles_from_result_file(const model::RobotModel& model, const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, 0, "", "cannot open the statics result");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw ParseError(path, 0, "", fmt::format("not JSON: {}", e.what()));
  }
  if (j.contains("robot") && j["robot"].is_string() && j["robot"].get<std::string>() != model.description().name)
    throw ParseError(path, 0, "robot",
                     fmt::format("the result is of robot '{}', not of '{}'", j["robot"].get<std::string>(),
                                 model.description().name));
  if (!j.contains("joint_angles_rad") || !j["joint_angles_rad"].is_array())
    throw ParseError(path, 0, "joint_angles_rad", "missing: write the result with `slender statics … --json`");
  const auto& a = j["joint_angles_rad"];
  if (static_cast<int>(a.size()) != model.coordinate_count())
    throw ParseError(path, 0, "joint_angles_rad",
                     fmt::format("{} values for a robot of {} joint coordinates", a.size(), model.coordinate_count()));
  VectorX q(model.coordinate_count());
  for (int i = 0; i < q.size(); ++i) {
    if (!a[i].is_number() || !std::isfinite(a[i].get<double>()))
      throw ParseError(path, 0, fmt::format("joint_angles_rad[{}]", i), "not a finite number");
    q[i] = a[i].get<double>();
  }
  return q;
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

}  // namespace slender::io
