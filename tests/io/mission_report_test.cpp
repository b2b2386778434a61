// DIR/index.html of `mission --out` (io::mission_report_html, docs/viewer.md): the plots inline,
// the viewer's page in an iframe, and without one the note that there is no 3D view.
#include "slender/io/mission_report.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace slender::io {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::vector<std::pair<std::string, std::string>> kFiles = {
    {"clearance.svg", "<?xml version=\"1.0\"?>\n<svg id=\"plot\"></svg>\n"}, {"summary.json", "{}"}};

TEST(MissionReport, WithoutTheViewersPageItSaysThereIsNo3DView) {
  const std::string html = mission_report_html("slender mission", true, "feed travel 769 mm", kFiles, "");
  EXPECT_THAT(html, HasSubstr("No 3D view"));
  EXPECT_THAT(html, HasSubstr("-DSLENDER_VIEWER=OFF"));
  EXPECT_THAT(html, Not(HasSubstr("<iframe")));
  EXPECT_THAT(html, HasSubstr("<svg id=\"plot\">"));  // the plot inline, without its XML prolog
  EXPECT_THAT(html, Not(HasSubstr("<?xml")));
  EXPECT_THAT(html, HasSubstr("<a href=\"summary.json\">"));
  EXPECT_THAT(html, HasSubstr("feed travel 769 mm"));
}

TEST(MissionReport, TheViewersPageGoesIntoAnIframeEscaped) {
  const std::string html =
      mission_report_html("slender mission", false, "a < b", kFiles, "<html><p class=\"x\">&</p></html>");
  EXPECT_THAT(html, HasSubstr("srcdoc=\"&lt;html&gt;&lt;p class=&quot;x&quot;&gt;&amp;&lt;/p&gt;&lt;/html&gt;\""));
  EXPECT_THAT(html, HasSubstr("a &lt; b"));
  EXPECT_THAT(html, HasSubstr("NOT done"));
}

}  // namespace
}  // namespace slender::io
