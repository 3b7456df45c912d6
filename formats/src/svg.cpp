#include "percept/formats/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace percept::formats::svg {

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::vector<double> ticks(double lo, double hi, int target) {
  if (lo > hi) std::swap(lo, hi);
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> out;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step)
    out.push_back(std::fabs(t) < 1e-12 * step ? 0.0 : t);
  return out;
}

Plot::Plot(double width, double height, double left, double right, double top, double bottom)
    : width_(width), height_(height), left_(left), right_(right), top_(top), bottom_(bottom) {}

// An empty or reversed range grows by 0.5 on each side. One narrower than a millionth of its
// values (equal values padded by 1e-9) would give ticks that all print as the same number: it
// becomes one unit wide around its middle.
static void widen_if_degenerate(double& lo, double& hi) {
  if (!(hi > lo)) {
    lo -= 0.5;
    hi += 0.5;
  } else if (hi - lo <= 1e-6 * std::max(std::abs(lo), std::abs(hi))) {
    const double middle = lo + (hi - lo) / 2;
    lo = middle - 0.5;
    hi = middle + 0.5;
  }
}

void Plot::x_range(double lo, double hi) {
  widen_if_degenerate(lo, hi);
  x0_ = lo;
  x1_ = hi;
}
void Plot::y_range(double lo, double hi) {
  widen_if_degenerate(lo, hi);
  y0_ = lo;
  y1_ = hi;
}
void Plot::x_range_categories(std::size_t n) { x_range(-0.5, static_cast<double>(n) - 0.5); }

double Plot::X(double x) const {
  return left_ + (x - x0_) / (x1_ - x0_) * (width_ - left_ - right_);
}
double Plot::Y(double y) const {
  return height_ - bottom_ - (y - y0_) / (y1_ - y0_) * (height_ - top_ - bottom_);
}

void Plot::title(const std::string& t) {
  body_ += "<text x=\"" + num(width_ / 2) +
           "\" y=\"16\" text-anchor=\"middle\" font-size=\"13\" "
           "font-weight=\"bold\">" +
           escape(t) + "</text>";
}

static std::string tick_label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void Plot::x_axis(const std::string& label, bool grid) {
  const double y = height_ - bottom_;
  line(x0_, y0_, x1_, y0_, "#333", 1);
  for (double t : ticks(x0_, x1_)) {
    if (grid) line(t, y0_, t, y1_, "#e4e4e4", 1);
    body_ += "<line x1=\"" + num(X(t)) + "\" x2=\"" + num(X(t)) + "\" y1=\"" + num(y) + "\" y2=\"" +
             num(y + 4) + "\" stroke=\"#333\"/>";
    text(X(t), y + 16, tick_label(t));
  }
  if (!label.empty()) text((left_ + width_ - right_) / 2, height_ - 6, label);
}

void Plot::y_axis(const std::string& label, bool grid) {
  line(x0_, y0_, x0_, y1_, "#333", 1);
  for (double t : ticks(y0_, y1_,
                        std::abs(y1_ - y0_) >= 4 && std::abs(y1_ - y0_) <= 25
                            ? static_cast<int>(std::abs(y1_ - y0_))
                            : 6)) {
    if (grid) line(x0_, t, x1_, t, "#e4e4e4", 1);
    body_ += "<line x1=\"" + num(left_ - 4) + "\" x2=\"" + num(left_) + "\" y1=\"" + num(Y(t)) +
             "\" y2=\"" + num(Y(t)) + "\" stroke=\"#333\"/>";
    text(left_ - 7, Y(t) + 4, tick_label(t), "end");
  }
  if (!label.empty()) text(14, (top_ + height_ - bottom_) / 2, label, "middle", 11, -90);
}

void Plot::subtitle(const std::string& t) {
  body_ += "<text x=\"" + num(width_ / 2) +
           "\" y=\"31\" text-anchor=\"middle\" font-size=\"11\" fill=\"#444\">" + escape(t) +
           "</text>";
}

void Plot::x_categories(const std::vector<std::string>& labels, const std::string& label) {
  line(x0_, y0_, x1_, y0_, "#333", 1);
  std::size_t longest = 0;
  for (const auto& l : labels) longest = std::max(longest, l.size());
  const bool rotate =
      longest * 6.5 > (width_ - left_ - right_) / std::max<std::size_t>(1, labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const double x = X(static_cast<double>(i)), y = height_ - bottom_ + 14;
    if (rotate)
      text(x + 3, y - 4, labels[i], "end", 10, -35);
    else
      text(x, y, labels[i], "middle", 10);
  }
  if (!label.empty()) text((left_ + width_ - right_) / 2, height_ - 4, label);
}

void Plot::point(double x, double y, const std::string& c, double r, const std::string& tip) {
  body_ += "<circle cx=\"" + num(X(x)) + "\" cy=\"" + num(Y(y)) + "\" r=\"" + num(r) +
           "\" fill=\"" + c + "\">";
  if (!tip.empty()) body_ += "<title>" + escape(tip) + "</title>";
  body_ += "</circle>";
}

void Plot::line(double x1, double y1, double x2, double y2, const std::string& c, double w,
                const std::string& dash) {
  body_ += "<line x1=\"" + num(X(x1)) + "\" y1=\"" + num(Y(y1)) + "\" x2=\"" + num(X(x2)) +
           "\" y2=\"" + num(Y(y2)) + "\" stroke=\"" + c + "\" stroke-width=\"" + num(w) + "\"" +
           (dash.empty() ? "" : " stroke-dasharray=\"" + dash + "\"") + "/>";
}

void Plot::polyline(const std::vector<std::pair<double, double>>& points, const std::string& c,
                    double w) {
  body_ += "<polyline fill=\"none\" stroke=\"" + c + "\" stroke-width=\"" + num(w) + "\" points=\"";
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i) body_ += ' ';
    body_ += num(X(points[i].first)) + ',' + num(Y(points[i].second));
  }
  body_ += "\"/>";
}

void Plot::rect(double x1, double y1, double x2, double y2, const std::string& fill,
                const std::string& stroke, const std::string& dash) {
  const double a = std::min(X(x1), X(x2)), b = std::min(Y(y1), Y(y2));
  body_ += "<rect x=\"" + num(a) + "\" y=\"" + num(b) + "\" width=\"" +
           num(std::fabs(X(x2) - X(x1))) + "\" height=\"" + num(std::fabs(Y(y2) - Y(y1))) +
           "\" fill=\"" + fill + "\" stroke=\"" + stroke + "\"" +
           (dash.empty() ? "" : " stroke-dasharray=\"" + dash + "\"") + "/>";
}

void Plot::text(double x, double y, const std::string& s, const std::string& anchor, double size,
                double rotate) {
  body_ += "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" text-anchor=\"" + anchor +
           "\" font-size=\"" + num(size) + "\"";
  if (rotate != 0)
    body_ += " transform=\"rotate(" + num(rotate) + " " + num(x) + " " + num(y) + ")\"";
  body_ += '>';
  body_ += escape(s);
  body_ += "</text>";
}

void Plot::box(double x, double w, double mn, double q1, double med, double q3, double mx,
               const std::string& c) {
  line(x, mn, x, q1, "#333", 1);
  line(x, q3, x, mx, "#333", 1);
  line(x - w / 4, mn, x + w / 4, mn, "#333", 1);
  line(x - w / 4, mx, x + w / 4, mx, "#333", 1);
  rect(x - w / 2, q1, x + w / 2, q3, c, "#333");
  line(x - w / 2, med, x + w / 2, med, "#000", 2);
}

std::string Plot::str() const {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width_) + "\" height=\"" +
         num(height_) + "\" viewBox=\"0 0 " + num(width_) + " " + num(height_) +
         "\" font-family=\"sans-serif\">" + body_ + "</svg>";
}

const std::string& color(std::size_t i) {
  static const std::vector<std::string> palette{"#0072B2", "#E69F00", "#009E73", "#D55E00",
                                                "#CC79A7", "#56B4E9", "#F0E442", "#000000"};
  return palette[i % palette.size()];
}

}  // namespace percept::formats::svg
