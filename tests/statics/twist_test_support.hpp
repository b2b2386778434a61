#pragma once
// The twist tests' robots and options (twist_statics_test.cpp and its long part).
#include <vector>

#include "slender/statics/solvers.hpp"
#include "statics_test_support.hpp"

namespace slender::test {

inline model::RobotModel torsion_rigid(const model::RobotModel& base) {
  return test::variant(
      [](model::RobotDescription& d) {
        for (auto& s : d.sections) s.backbone.torsion = model::Torsion::Rigid;
      },
      base);
}

inline std::vector<statics::FrictionDirection> frictionless(const model::RobotModel& model) {
  return statics::uniform_directions(model, statics::FrictionDirection::None);
}

inline statics::Options tight() {
  statics::Options o;
  o.stability = statics::StabilityCheck::None;
  return o;
}

}  // namespace slender::test
