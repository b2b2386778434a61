#include "io/detail/svg_plot.hpp"

#include <cmath>
#include <limits>
#include <regex>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "slender/core/error.hpp"

namespace slender::io::detail {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;

size_t count(const std::string& text, const std::string& needle) {
  size_t n = 0;
  for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + needle.size())) ++n;
  return n;
}

/// Every '<' opens a tag that closes with '>', and non-self-closing elements balance.
void expect_well_formed(const std::string& svg) {
  std::vector<std::string> stack;
  const std::regex tag(R"(<(/?)([A-Za-z][\w:-]*)[^<>]*?(/?)>)");
  size_t checked = 0;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), tag); it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    ++checked;
    if (m[3] == "/") continue;
    if (m[1] == "/") {
      ASSERT_FALSE(stack.empty()) << "closing </" << m[2] << "> without an opening tag";
      ASSERT_EQ(stack.back(), m[2].str());
      stack.pop_back();
    } else {
      stack.push_back(m[2]);
    }
  }
  EXPECT_TRUE(stack.empty()) << "unclosed <" << (stack.empty() ? "" : stack.back()) << ">";
  // '<' only ever starts a tag or the XML declaration.
  EXPECT_EQ(count(svg, "<") - count(svg, "<?xml"), checked);
}

Plot sample_plot() {
  Plot p;
  p.title = "μ vs θ <test> & more";
  p.x = {"cable angle θ", "°"};
  p.y = {"friction coefficient μ", "–"};
  PlotSeries a;
  a.label = "measured";
  a.x = {1.25, 5, 10.25, 15, 20};
  a.y = {0.12, 0.14, 0.18, 0.22, 0.28};
  a.y_error = {0.01, 0.005, 0, 0.004, 0.002};
  PlotSeries b;
  b.label = "fit";
  b.points = false;
  b.line = true;
  b.x = {0, 10, 20};
  b.y = {0.12, 0.18, 0.28};
  p.series = {a, b};
  return p;
}

TEST(SvgPlot, IsWellFormedWithTitleAxisLabelsAndLegend) {
  const std::string svg = render_svg(sample_plot());
  EXPECT_THAT(svg, HasSubstr("<?xml version=\"1.0\" encoding=\"UTF-8\"?>"));
  EXPECT_THAT(svg, HasSubstr("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"720\" height=\"480\""));
  EXPECT_THAT(svg, HasSubstr("</svg>"));
  EXPECT_THAT(svg, HasSubstr("μ vs θ &lt;test&gt; &amp; more"));
  EXPECT_THAT(svg, Not(HasSubstr("<test>")));
  EXPECT_THAT(svg, HasSubstr(">cable angle θ [°]</text>"));
  EXPECT_THAT(svg, HasSubstr(">friction coefficient μ [–]</text>"));
  EXPECT_THAT(svg, HasSubstr("class=\"legend\""));
  EXPECT_THAT(svg, HasSubstr(">measured</text>"));
  EXPECT_THAT(svg, HasSubstr(">fit</text>"));
  expect_well_formed(svg);
}

TEST(SvgPlot, OneMarkerPerPointOneLinePerSeriesOneBarPerError) {
  const std::string svg = render_svg(sample_plot());
  EXPECT_EQ(count(svg, "class=\"point\""), 5u);
  EXPECT_EQ(count(svg, "class=\"line\""), 1u);
  EXPECT_EQ(count(svg, "class=\"error-bar\""), 4u);  // one error is zero
  EXPECT_EQ(count(svg, "class=\"legend-marker\""), 1u);
  EXPECT_EQ(count(svg, "<g class=\"series\""), 2u);
}

TEST(SvgPlot, NonFinitePointsAreSkippedAndBreakTheLine) {
  Plot p;
  PlotSeries s;
  s.line = true;
  s.x = {0, 1, 2, 3, 4};
  s.y = {0, 1, std::numeric_limits<double>::quiet_NaN(), 3, 4};
  p.series = {s};
  const std::string svg = render_svg(p);
  EXPECT_EQ(count(svg, "class=\"point\""), 4u);
  const auto at = svg.find("class=\"line\" d=\"");
  ASSERT_NE(at, std::string::npos);
  const std::string d = svg.substr(at, svg.find('"', at + 16) - at);
  EXPECT_EQ(count(d, "M"), 2u);
  EXPECT_EQ(count(d, "L"), 2u);
  EXPECT_THAT(svg, Not(HasSubstr("class=\"legend\"")));  // no labels, no legend
}

TEST(SvgPlot, TicksAreNiceAndCoverTheData) {
  using ::testing::DoubleNear;
  using ::testing::Pointwise;
  EXPECT_THAT(nice_ticks(0.0, 1.0, 6), Pointwise(DoubleNear(1e-12), std::vector<double>{0.0, 0.2, 0.4, 0.6, 0.8, 1.0}));
  EXPECT_THAT(nice_ticks(0.3, 20.7, 6), ElementsAre(0.0, 5.0, 10.0, 15.0, 20.0, 25.0));
  const auto t = nice_ticks(-0.013, 0.29, 6);
  EXPECT_LE(t.front(), -0.013);
  EXPECT_GE(t.back(), 0.29);
  EXPECT_NEAR(t[1] - t[0], 0.1, 1e-12);
  const std::string svg = render_svg(sample_plot());
  EXPECT_THAT(svg, HasSubstr(">0.15</text>"));  // y ticks to two decimals
  EXPECT_THAT(svg, HasSubstr(">20</text>"));    // x ticks as integers
}

TEST(SvgPlot, FixedRangesAreKept) {
  Plot p = sample_plot();
  p.y.min = 0.0;
  p.y.max = 0.5;
  p.x.min = -10.0;
  const std::string svg = render_svg(p);
  EXPECT_THAT(svg, HasSubstr(">0.5</text>"));
  EXPECT_THAT(svg, HasSubstr(">-10</text>"));
}

TEST(SvgPlot, EqualAspectDrawsCirclesRound) {
  Plot p;
  p.equal_aspect = true;
  p.x = {"y", "mm"};
  p.y = {"z", "mm"};
  PlotSeries s;
  s.x = {0, 100};
  s.y = {0, 10};
  p.series = {s};
  p.circles = {{50.0, 0.0, 40.0, "C of radius 40 mm", "", true, 1.2}};
  const std::string svg = render_svg(p);
  EXPECT_EQ(count(svg, "<circle class=\"shape-circle\""), 1u);
  EXPECT_EQ(count(svg, "<ellipse"), 0u);
  // The circle's radius in px is the same on both axes: check through the tick spacing.
  const std::regex r_attr(R"re(class="shape-circle" cx="[-\d.]+" cy="[-\d.]+" r="([\d.]+)")re");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, r_attr));
  EXPECT_GT(std::stod(m[1]), 10.0);
  expect_well_formed(svg);

  p.equal_aspect = false;
  const std::string stretched = render_svg(p);
  EXPECT_EQ(count(stretched, "<ellipse class=\"shape-circle\""), 1u);
}

TEST(SvgPlot, EmptyPlotStillRenders) {
  const std::string svg = render_svg(Plot{});
  EXPECT_THAT(svg, HasSubstr("<svg"));
  expect_well_formed(svg);
}

TEST(SvgPlot, BadInputIsAnError) {
  Plot p = sample_plot();
  p.series[0].y.pop_back();
  EXPECT_THROW((void)render_svg(p), InvalidArgument);
  p = sample_plot();
  p.series[0].y_error = {1.0};
  EXPECT_THROW((void)render_svg(p), InvalidArgument);
  p = sample_plot();
  p.series[0].y_error[0] = -1.0;
  EXPECT_THROW((void)render_svg(p), InvalidArgument);
  p = sample_plot();
  p.x.min = 3.0;
  p.x.max = 3.0;
  EXPECT_THROW((void)render_svg(p), InvalidArgument);
  p = sample_plot();
  p.circles = {{0.0, 0.0, -1.0, "", "", true, 1.0}};
  EXPECT_THROW((void)render_svg(p), InvalidArgument);
  p = sample_plot();
  p.width = 10;
  EXPECT_THROW((void)render_svg(p), InvalidArgument);
}

TEST(SvgPlot, EscapesXml) { EXPECT_EQ(xml_escape("a<b>&\"'"), "a&lt;b&gt;&amp;&quot;&apos;"); }

}  // namespace
}  // namespace slender::io::detail
