// The reports' SVG kit (formats/svg.hpp): its markup is what both reports embed, so the bytes of
// a small figure are pinned here (report.html of `percept analyze` is byte-identical with them).
#include "percept/formats/svg.hpp"

#include <gtest/gtest.h>

namespace percept::formats::svg {
namespace {

TEST(Svg, EscapesNumbersAndTicks) {
  EXPECT_EQ(escape("a<b>&\"c\""), "a&lt;b&gt;&amp;&quot;c&quot;");
  EXPECT_EQ(num(1.0 / 3), "0.33");
  EXPECT_EQ(ticks(0, 1, 4), (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));
  EXPECT_EQ(ticks(-3, 7), (std::vector<double>{-2, 0, 2, 4, 6}));
  EXPECT_EQ(color(0), "#0072B2");
  EXPECT_EQ(color(8), color(0));  // the palette repeats
}

TEST(Svg, AFigureIsPinnedMarkup) {
  Plot p(200, 100, 30, 10, 20, 20);
  p.x_range(0, 2);
  p.y_range(0, 1);
  p.title("t<1>");
  p.x_axis("x");
  p.polyline({{0, 0}, {1, 0.5}, {2, 1}}, color(1));
  p.point(1, 0.5, color(0), 2, "tip");
  EXPECT_EQ(
      p.str(),
      R"(<svg xmlns="http://www.w3.org/2000/svg" width="200.00" height="100.00" viewBox="0 0 200.00 100.00" font-family="sans-serif">)"
      R"(<text x="100.00" y="16" text-anchor="middle" font-size="13" font-weight="bold">t&lt;1&gt;</text>)"
      R"(<line x1="30.00" y1="80.00" x2="190.00" y2="80.00" stroke="#333" stroke-width="1.00"/>)"
      R"(<line x1="30.00" x2="30.00" y1="80.00" y2="84.00" stroke="#333"/>)"
      R"(<text x="30.00" y="96.00" text-anchor="middle" font-size="11.00">0</text>)"
      R"(<line x1="70.00" x2="70.00" y1="80.00" y2="84.00" stroke="#333"/>)"
      R"(<text x="70.00" y="96.00" text-anchor="middle" font-size="11.00">0.5</text>)"
      R"(<line x1="110.00" x2="110.00" y1="80.00" y2="84.00" stroke="#333"/>)"
      R"(<text x="110.00" y="96.00" text-anchor="middle" font-size="11.00">1</text>)"
      R"(<line x1="150.00" x2="150.00" y1="80.00" y2="84.00" stroke="#333"/>)"
      R"(<text x="150.00" y="96.00" text-anchor="middle" font-size="11.00">1.5</text>)"
      R"(<line x1="190.00" x2="190.00" y1="80.00" y2="84.00" stroke="#333"/>)"
      R"(<text x="190.00" y="96.00" text-anchor="middle" font-size="11.00">2</text>)"
      R"(<text x="110.00" y="94.00" text-anchor="middle" font-size="11.00">x</text>)"
      R"(<polyline fill="none" stroke="#E69F00" stroke-width="1.50" points="30.00,80.00 110.00,50.00 190.00,20.00"/>)"
      R"(<circle cx="110.00" cy="50.00" r="2.00" fill="#0072B2"><title>tip</title></circle></svg>)");
}

// Equal values padded by 1e-9 (the Q-Q plot of a task whose proportions are all 0.5) gave an
// axis of five ticks that all read "0.5": such a range is one unit wide around its middle.
TEST(Svg, ARangeAsNarrowAsRoundingNoiseIsWidened) {
  Plot p(200, 100, 30, 10, 20, 20);
  p.x_range(0, 1);
  p.y_range(0.5 - 5e-11, 0.5 + 5e-11);
  p.y_axis("y");
  const std::string svg = p.str();
  for (const char* tick : {">0<", ">0.2<", ">0.8<", ">1<"})  // 0 to 1 in steps of 0.2
    EXPECT_NE(svg.find(tick), std::string::npos) << tick << " in " << svg;
  // A narrow range of small values is a real range: it keeps its ticks.
  Plot q(200, 100, 30, 10, 20, 20);
  q.x_range(0, 1);
  q.y_range(1e-12, 3e-12);
  q.y_axis("y");
  EXPECT_NE(q.str().find(">2e-12<"), std::string::npos) << q.str();
}

}  // namespace
}  // namespace percept::formats::svg
