// Insertions that used to stop with "statics did not converge" (issue 13), as regression tests:
// the default insertion (`slender navigate`: the scene's path, its surfaces, statics every 1 mm of
// feed, the port's wall out of the statics) at a feed step and payload must now complete, and
// every step's statics be a physical answer for its shape. The whole insertion at 0.5 mm steps
// is in statics_stalls_long_test.cpp (2 min under the sanitizers).
#include <limits>

#include "statics_stalls_support.hpp"

namespace slender::planning {
namespace {

using test::expect_physical_insertion;

// 2 mm steps with the 125 g tool (the scene's default payload) stopped at 588 mm: section 5,
// four joints on each of its asymmetric interlocks (−1.25°, +11.25°), its sum 0.022° inside that
// extreme; the active set freed a joint the sum then held at −1.272°, past its interlock, and
// every fallback ended there or at its iteration cap.
TEST(PlanningStalls, TwoMillimetreStepsWithTheToolPass588mm) {
  expect_physical_insertion(0.002, 0.125, 0.600);
}

}  // namespace
}  // namespace slender::planning
