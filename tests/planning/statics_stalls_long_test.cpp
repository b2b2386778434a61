// The whole default insertion at 0.5 mm steps, which used to stop with "statics did not converge"
// at 588 mm (issue 13): a `long` test (about 5 s in Release, 2 min under the sanitizers).
#include <limits>

#include "statics_stalls_support.hpp"

namespace slender::planning {
namespace {

using test::expect_physical_insertion;

// The same stop at 0.5 mm steps (main: 588 mm): the whole insertion, about 5 s in Release.
TEST(PlanningStalls, HalfMillimetreStepsInsertFully) {
  expect_physical_insertion(0.0005, 0.125, std::numeric_limits<double>::quiet_NaN());
}

}  // namespace
}  // namespace slender::planning
