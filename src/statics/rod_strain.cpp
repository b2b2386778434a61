#include "slender/statics/rod_strain.hpp"

#include <cmath>

#include <fmt/format.h>

#include "slender/core/error.hpp"

namespace slender::statics {

RodStrain peak_rod_strain(const model::RobotModel& model, const VectorX& q) {
  if (q.size() != model.coordinate_count())
    throw InvalidArgument(fmt::format("peak rod strain: expected {} joint coordinates, got {}", model.coordinate_count(),
                                      q.size()));
  RodStrain out;
  for (int i = 0; i < static_cast<int>(model.joints().size()); ++i) {
    const auto& j = model.joints()[i];
    // The bend's magnitude: the one angle of a pivot joint, |(β_x, β_y)| of a continuous one.
    const double bend = j.axis == model::JointAxis::XY ? std::hypot(q[j.coordinate], q[j.coordinate + 1])
                                                         : std::abs(q[j.coordinate]);
    const double strain = j.rod_strain_per_rad * bend;
    if (out.joint < 0 || strain > out.strain) {
      out.strain = strain;
      out.joint = i;
      out.limit = j.rod_strain_limit;
    }
    if (out.over_limit_joint < 0 && strain > j.rod_strain_limit) out.over_limit_joint = i;
  }
  return out;
}

}  // namespace slender::statics
