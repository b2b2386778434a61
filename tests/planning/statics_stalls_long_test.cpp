// The half-millimetre insertion that used to stop with "statics did not converge" at 588–699 mm
// (issue 13): about 20 s in Release, so a long test.
#include <gtest/gtest.h>

#include <limits>

#include "planning_stalls_support.hpp"

namespace slender::planning {
namespace {

// The same stop as tests/planning/statics_stalls_test.cpp's: a section's sum just inside the
// extreme of its asymmetric interlocks, and the active set freeing a joint the sum held past its
// interlock.
TEST(PlanningStallsLong, HalfMillimetreStepsInsertFully) {
  expect_physical_insertion(0.0005, 0.125, std::numeric_limits<double>::quiet_NaN());
}

}  // namespace
}  // namespace slender::planning
