#pragma once
// Variants of the default robot for statics tests, built from its description.
#include <functional>

#include "slender/model/robot_model.hpp"
#include "test_support.hpp"

namespace slender::test {

inline model::RobotModel variant(const std::function<void(model::RobotDescription&)>& change,
                                 const model::RobotModel& base = default_robot()) {
  model::RobotDescription d = base.description();
  change(d);
  return model::RobotModel::compile(d);
}

inline void no_gravity(model::RobotDescription& d) { d.gravity_W.setZero(); }
inline void no_friction(model::RobotDescription& d) { d.friction.coefficients = {0, 0, 0}; }

}  // namespace slender::test
