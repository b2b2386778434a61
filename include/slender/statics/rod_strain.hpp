#pragma once
/// The backbone rods' peak bending strain in a solution (issue 16, model-notes §7): a rod of
/// diameter d bent by θ over its free length ℓ_f has outer-fibre strain ε = d·|θ|/(2·ℓ_f) (a
/// continuous backbone: its bend's magnitude over the segment). NiTi recovers from about 6 %;
/// above each section's backbone.strain_limit_pct the solution is flagged, not refused: the
/// statics is still the arm's, but the rods would not come back from it.
#include "slender/core/types.hpp"
#include "slender/model/robot_model.hpp"

namespace slender::statics {

struct RodStrain {
  double strain = 0.0;  ///< the largest outer-fibre strain over the joints [-]
  int joint = -1;       ///< where (0-based; −1 for a robot without joints)
  double limit = 0.0;   ///< that joint's recoverable strain [-]
  int over_limit_joint = -1;  ///< the first joint whose strain exceeds its own section's limit, −1 for none
  bool over_limit() const { return over_limit_joint >= 0; }
};

/// The peak rod strain at joint angles q.
/// @throws InvalidArgument for q of the wrong size.
RodStrain peak_rod_strain(const model::RobotModel& model, const VectorX& q);

}  // namespace slender::statics
