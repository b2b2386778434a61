#pragma once
/// The C's offset chosen from the loaded arm (scene key c_path.offset_mm: auto): the insertion is
/// planned once on the liner's mid-line with its statics, and the C is moved out by the loaded
/// tool's mean radial sag over the part of the C where the offset applies in full
/// (docs/planning.md, "The C offset chosen from the loaded arm").
#include "slender/model/robot_model.hpp"
#include "slender/planning/insertion.hpp"
#include "slender/planning/scene.hpp"

namespace slender::planning {

struct COffsetChoice {
  double offset = 0.0;       ///< the chosen offset, + outwards [m]
  int samples = 0;           ///< loaded tools measured
  double least_sag = 0.0, largest_sag = 0.0;  ///< of the samples [m]
  double from_feed = 0.0, to_feed = 0.0;      ///< the feeds measured [m]
  double plan_reached = 0.0;  ///< the feed the mid-line plan reached [m]
};

/// Plans `scene`'s insertion with the C on the mid-line (statics every `statics_every` steps) and
/// measures the sag. @throws InvalidArgument when the mid-line plan stops before the C, or the
/// offset would leave the annulus (naming c_path.offset_mm).
COffsetChoice choose_c_offset(const model::RobotModel& robot, const Scene& scene, const InsertionOptions& options,
                              int statics_every = 5);

}  // namespace slender::planning
