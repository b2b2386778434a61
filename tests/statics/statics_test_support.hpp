#pragma once
// Variants of the default robot for statics tests, built from its description.
#include <functional>

#include "slender/model/robot_model.hpp"
#include "slender/statics/generalized_forces.hpp"
#include "test_support.hpp"

namespace slender::test {

inline model::RobotModel variant(const std::function<void(model::RobotDescription&)>& change,
                                 const model::RobotModel& base = default_robot()) {
  model::RobotDescription d = base.description();
  change(d);
  return model::RobotModel::compile(d);
}

inline void no_gravity(model::RobotDescription& d) { d.gravity_W.setZero(); }

/// Q(q, T) without contact (and without a pivot land's moment): the passive forces and the cables'.
inline VectorX total_Q(const model::RobotModel& model, const VectorX& q, const VectorX& T, const statics::Load& load,
                       const std::vector<statics::FrictionDirection>& dirs) {
  statics::ConfigurationTerms t;
  statics::evaluate_terms(model, q, load, statics::direction_mask(dirs), false, t);
  VectorX Q = t.Q_passive;
  statics::add_cable_forces(model, t, T, dirs, Q);
  return Q;
}
inline void no_friction(model::RobotDescription& d) { d.friction.coefficients = {0, 0, 0}; }

}  // namespace slender::test
