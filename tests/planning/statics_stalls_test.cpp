// Insertions that used to stop with "statics did not converge" (issue 13), as regression tests:
// each must now complete, and every step's statics must be a physical answer for its shape.
#include <gtest/gtest.h>

#include "planning_stalls_support.hpp"

namespace slender::planning {
namespace {

// 2 mm steps with the 125 g tool (the scene's default payload) stopped at 588 mm: section 5,
// four joints on each of its asymmetric interlocks (−1.25°, +11.25°), its sum 0.022° inside that
// extreme; the active set freed a joint the sum then held at −1.272°, past its interlock, and
// every fallback ended there or at its iteration cap.
TEST(PlanningStalls, TwoMillimetreStepsWithTheToolPass588mm) {
  expect_physical_insertion(0.002, 0.125, 0.600);
}

}  // namespace
}  // namespace slender::planning
