// The HTML report of `percept metric temporal` draws its plots with the reports' one SVG kit
// (formats/svg.hpp): one figure per measure that has a finite value, a line per stimulus, the
// stimulus ids escaped in the legend.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "report_html.hpp"

namespace percept::metrics::temporal {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

StimulusMeasures stimulus(std::string id) {
  StimulusMeasures s;
  s.id = std::move(id);
  return s;
}

TEST(TemporalReport, PlotsThroughTheSharedSvgKit) {
  std::vector<StimulusMeasures> all{stimulus("a<1>"), stimulus("b&c")};
  for (auto& s : all)
    for (int f = 1; f <= 3; ++f) {
      FrameMeasures m;
      m.frame = f;
      m.coherence = f == 2 && s.id == "a<1>" ? NAN : 0.1 * f;  // a gap: left out of the line
      m.pops = f - 1;
      s.per_frame.push_back(m);
    }
  const std::string html = report_html(all);
  // Coherence and pops have values; the other measures are NaN (or absent) throughout.
  EXPECT_EQ(count(html, "<svg xmlns=\"http://www.w3.org/2000/svg\""), 2u);
  EXPECT_EQ(count(html, "<svg"), 2u);
  EXPECT_EQ(count(html, "<polyline fill=\"none\""), 4u);
  EXPECT_EQ(count(html, ">a&lt;1&gt;</text>"), 2u);  // the legends
  EXPECT_EQ(count(html, ">b&amp;c</text>"), 2u);
  EXPECT_NE(html.find("<td>a&lt;1&gt;</td>"), std::string::npos);  // the table
  // The coherence line of a<1> has two points (frame 2 is NaN), b&c's three.
  const auto first = html.find("points=\"");
  ASSERT_NE(first, std::string::npos);
  const std::string points = html.substr(first + 8, html.find('"', first + 8) - first - 8);
  EXPECT_EQ(count(points, ","), 2u) << points;
  EXPECT_NE(html.find(">frame</text>"), std::string::npos);
}

TEST(TemporalReport, NoFigureWithoutValues) {
  const std::vector<StimulusMeasures> all{stimulus("s")};
  const std::string html = report_html(all);
  EXPECT_EQ(count(html, "<svg"), 0u);
  EXPECT_NE(html.find("<td>s</td>"), std::string::npos);
}

}  // namespace
}  // namespace percept::metrics::temporal
