#pragma once
// Reading the project's own JSON results back (a plan, a statics result, a friction state): the
// file, its robot and its lists of numbers, each error naming the file and the field.
#include <cmath>
#include <fstream>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "slender/core/error.hpp"
#include "slender/core/types.hpp"
#include "slender/io/json_output.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::io::detail {

inline nlohmann::json read_json_file(const std::string& path, const char* what) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, 0, "", fmt::format("cannot open the {}", what));
  return parse_json(in, path);
}

inline void check_robot(const model::RobotModel& model, const nlohmann::json& j, const std::string& path, const char* what) {
  if (j.contains("robot") && j["robot"].is_string() && j["robot"].get<std::string>() != model.description().name)
    throw ParseError(path, 0, "robot",
                     fmt::format("the {} is of robot '{}', not of '{}'", what, j["robot"].get<std::string>(),
                                 model.description().name));
}

// `count` finite numbers in the array a; `where` names it in messages (e.g. "step_details[3].joint_angles_rad").
inline VectorX numbers_of(const nlohmann::json& a, int count, const std::string& path, const std::string& where) {
  if (!a.is_array()) throw ParseError(path, 0, where, "expected a list of numbers");
  if (static_cast<int>(a.size()) != count)
    throw ParseError(path, 0, where, fmt::format("{} values, expected {}", a.size(), count));
  VectorX v(count);
  for (int i = 0; i < count; ++i) {
    if (!a[i].is_number() || !std::isfinite(a[i].get<double>()))
      throw ParseError(path, 0, fmt::format("{}[{}]", where, i), "not a finite number");
    v[i] = a[i].get<double>();
  }
  return v;
}

inline VectorX numbers_at(const nlohmann::json& j, const char* key, int count, const std::string& path, const std::string& where,
                   const char* missing) {
  if (!j.contains(key)) throw ParseError(path, 0, where, missing);
  return numbers_of(j[key], count, path, where);
}

}  // namespace slender::io::detail
