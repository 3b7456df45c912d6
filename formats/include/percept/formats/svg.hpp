#pragma once
// The one SVG plotting kit of the reports (`percept analyze`'s report.html, the figures of
// chapters 10-11; `percept metric temporal`'s report.html): linear axes with nice ticks, and the
// primitives the figures need (points, lines, polylines, boxes, bars, text). Output is plain SVG
// markup, no scripts.
#include <string>
#include <utility>
#include <vector>

namespace percept::formats::svg {

std::string escape(const std::string& text);
std::string num(double v);  // compact coordinate

// Nice tick values covering [lo, hi].
std::vector<double> ticks(double lo, double hi, int target = 6);

class Plot {
 public:
  Plot(double width, double height, double left = 56, double right = 16, double top = 28,
       double bottom = 44);
  void x_range(double lo, double hi);
  void y_range(double lo, double hi);
  double X(double x) const;
  double Y(double y) const;

  void title(const std::string& text);
  // A second line under the title (test results): needs top ≥ 40.
  void subtitle(const std::string& text);
  void x_axis(const std::string& label, bool grid = false);
  void y_axis(const std::string& label, bool grid = true);
  // Category axis: labels at x = 0..n−1 (rotated when long).
  void x_categories(const std::vector<std::string>& labels, const std::string& label);
  void x_range_categories(std::size_t n);

  void point(double x, double y, const std::string& color, double r = 3.5,
             const std::string& tip = "");
  void line(double x1, double y1, double x2, double y2, const std::string& color,
            double width = 1.5, const std::string& dash = "");
  // A line through `points` (data coordinates), e.g. a measure over time.
  void polyline(const std::vector<std::pair<double, double>>& points, const std::string& color,
                double width = 1.5);
  void rect(double x1, double y1, double x2, double y2, const std::string& fill,
            const std::string& stroke = "none", const std::string& dash = "");
  void text(double x, double y, const std::string& s, const std::string& anchor = "middle",
            double size = 11, double rotate = 0);
  // Box plot at category x (width in x units) from a five-number summary.
  void box(double x, double width, double mn, double q1, double med, double q3, double mx,
           const std::string& color);
  // Raw pixel-space markup.
  void raw(const std::string& markup) { body_ += markup; }
  double left() const { return left_; }
  double right_edge() const { return width_ - right_; }
  double top() const { return top_; }
  double bottom_edge() const { return height_ - bottom_; }

  std::string str() const;

 private:
  double width_, height_, left_, right_, top_, bottom_;
  double x0_ = 0, x1_ = 1, y0_ = 0, y1_ = 1;
  std::string body_;
};

// A qualitative palette (Okabe–Ito), readable by colour-blind readers.
const std::string& color(std::size_t i);

}  // namespace percept::formats::svg
