#include "slender/io/progress.hpp"

#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace slender::io {
namespace {

using ::testing::HasSubstr;

TEST(Progress, QuietIsNeverShownAndFinishSaysWhatWasDone) {
  std::ostringstream quiet_err, shown_err;
  Progress quiet(quiet_err, {false, true});
  EXPECT_FALSE(quiet.is_enabled());
  Progress shown(shown_err, {true, false});
  ASSERT_TRUE(shown.is_enabled());
  shown.start("insertion");
  shown.step_callback()(2, 3);  // the last step
  shown.finish();
  EXPECT_THAT(shown_err.str(), HasSubstr("slender: insertion 3/3 steps, "));
}

}  // namespace
}  // namespace slender::io
