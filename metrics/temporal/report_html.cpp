// The HTML report of `percept metric temporal`: a table of the per-stimulus measures and one
// line plot over time per measure, drawn with the reports' one SVG kit (formats/svg.hpp).
#include "report_html.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "percept/formats/svg.hpp"

namespace percept::metrics::temporal {
namespace {

namespace svg = formats::svg;
using svg::escape;

// A table cell: 4 significant digits, "–" for a measure that does not apply.
std::string fmt(double v, int digits = 4) {
  if (!std::isfinite(v)) return "–";
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

// One measure over the frames, a line per stimulus and a legend of the stimuli on the right;
// empty when no stimulus has a finite value.
std::string plot(const std::vector<StimulusMeasures>& all, const std::string& title,
                 const std::function<double(const FrameMeasures&)>& value) {
  double lo = INFINITY, hi = -INFINITY;
  int frames = 1;
  for (const auto& s : all)
    for (const auto& f : s.per_frame) {
      frames = std::max(frames, f.frame);
      const double v = value(f);
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    }
  if (!std::isfinite(lo)) return "";
  lo = std::min(lo, 0.0);
  if (hi <= lo) hi = lo + 1;
  svg::Plot p(640, std::max(260.0, 64 + 14.0 * static_cast<double>(all.size())), 60, 170, 28, 40);
  p.x_range(0, frames);
  p.y_range(lo, hi);
  p.title(title);
  p.y_axis("", true);
  p.x_axis("frame");
  for (std::size_t i = 0; i < all.size(); ++i) {
    std::vector<std::pair<double, double>> points;
    for (const auto& f : all[i].per_frame)
      if (const double v = value(f); std::isfinite(v)) points.emplace_back(f.frame, v);
    p.polyline(points, svg::color(i));
    const double y = p.top() + 14 * static_cast<double>(i) + 8;
    p.raw("<rect x=\"" + svg::num(p.right_edge() + 8) + "\" y=\"" + svg::num(y - 8) +
          "\" width=\"10\" height=\"10\" fill=\"" + svg::color(i) + "\"/>");
    p.text(p.right_edge() + 22, y + 1, all[i].id, "start");
  }
  return p.str();
}

}  // namespace

std::string report_html(const std::vector<StimulusMeasures>& all) {
  std::ostringstream o;
  o << "<!doctype html>\n<html><head><meta charset='utf-8'><title>Temporal measures</title>"
       "<style>body{font-family:sans-serif;margin:2em}td,th{padding:2px 8px;text-align:right}"
       "th{background:#eee}</style></head><body>\n<h1>Temporal measures</h1>\n"
       "<p>Definitions: docs/temporal-metrics.md. Lower is better for every column.</p>\n"
       "<table><tr><th>stimulus</th><th>group</th><th>coherence</th><th>coherence ⊥</th><th>EPE "
       "px</th>"
       "<th>motion px</th><th>residual σ</th><th>continuous σ</th><th>pops</th>"
       "<th>flat scale</th><th>flat orient °</th><th>flat aniso</th><th>local ACE</th></tr>\n";
  for (const auto& s : all)
    o << "<tr><td>" << escape(s.id) << "</td><td>" << escape(s.group) << "</td><td>"
      << fmt(s.coherence) << "</td><td>" << fmt(s.coherence_normal) << "</td><td>" << fmt(s.epe_px)
      << "</td><td>" << fmt(s.motion_px) << "</td><td>" << fmt(s.residual) << "</td><td>"
      << fmt(s.continuous) << "</td><td>" << s.pops << "</td><td>" << fmt(s.flat_scale)
      << "</td><td>" << fmt(s.flat_orientation) << "</td><td>" << fmt(s.flat_anisotropy)
      << "</td><td>" << fmt(s.flat_ace) << "</td></tr>\n";
  o << "</table>\n";
  const std::pair<const char*, std::function<double(const FrameMeasures&)>> plots[] = {
      {"motion coherence: Σ|f − m| / Σ|m|", [](const FrameMeasures& f) { return f.coherence; }},
      {"motion coherence, normal component: Σ|(f − m)·n| / Σ|m·n|",
       [](const FrameMeasures& f) { return f.coherence_normal; }},
      {"residual after warping by the flow (pattern σ)",
       [](const FrameMeasures& f) { return f.residual; }},
      {"continuous change, pops left out (pattern σ)",
       [](const FrameMeasures& f) { return f.continuous; }},
      {"pop events per frame", [](const FrameMeasures& f) { return double(f.pops); }},
      {"flatness: local ACE against the reference",
       [](const FrameMeasures& f) { return f.has_flat ? f.flat.ace : NAN; }},
      {"flatness: mean |log2 frequency ratio|",
       [](const FrameMeasures& f) { return f.has_flat ? f.flat.scale : NAN; }},
      {"flatness: mean orientation difference (degrees)",
       [](const FrameMeasures& f) { return f.has_flat ? f.flat.orientation : NAN; }}};
  for (const auto& [title, value] : plots) o << "<div>" << plot(all, title, value) << "</div>\n";
  o << "</body></html>\n";
  return o.str();
}

}  // namespace percept::metrics::temporal
