// A small SVG line plot (analysis/src/svg.cpp is not a public header of percept_analysis, and
// metrics may not depend on analysis): axes, ticks, one polyline per stimulus, a legend.
#include "report_svg.hpp"

#include <algorithm>
#include <functional>
#include <sstream>

namespace percept::metrics::temporal {
namespace {

const char* kColours[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e",
                          "#e6ab02", "#a6761d", "#666666", "#1f78b4", "#b2df8a"};

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else if (c == '"')
      o += "&quot;";
    else
      o += c;
  }
  return o;
}

std::string fmt(double v, int digits = 4) {
  if (!std::isfinite(v)) return "–";
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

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
  const double W = 640, H = 260, L = 60, R = 170, T = 24, B = 36;
  auto X = [&](double f) { return L + (W - L - R) * f / frames; };
  auto Y = [&](double v) { return H - B - (H - T - B) * (v - lo) / (hi - lo); };
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H
    << "' font-family='sans-serif' font-size='11'>\n<text x='" << L << "' y='14' font-size='13'>"
    << escape(title) << "</text>\n";
  o << "<line x1='" << L << "' y1='" << H - B << "' x2='" << W - R << "' y2='" << H - B
    << "' stroke='black'/><line x1='" << L << "' y1='" << T << "' x2='" << L << "' y2='" << H - B
    << "' stroke='black'/>\n";
  for (int i = 0; i <= 4; ++i) {
    const double v = lo + (hi - lo) * i / 4, f = frames * i / 4.0;
    o << "<text x='" << L - 4 << "' y='" << Y(v) + 4 << "' text-anchor='end'>" << fmt(v, 3)
      << "</text><text x='" << X(f) << "' y='" << H - B + 14 << "' text-anchor='middle'>"
      << fmt(f, 3) << "</text>\n";
  }
  o << "<text x='" << (L + W - R) / 2 << "' y='" << H - 4
    << "' text-anchor='middle'>frame</text>\n";
  for (std::size_t i = 0; i < all.size(); ++i) {
    const char* c = kColours[i % 10];
    o << "<polyline fill='none' stroke='" << c << "' stroke-width='1.5' points='";
    for (const auto& f : all[i].per_frame) {
      const double v = value(f);
      if (std::isfinite(v)) o << X(f.frame) << ',' << Y(v) << ' ';
    }
    o << "'/>\n<text x='" << W - R + 8 << "' y='" << T + 14 * i + 8 << "' fill='" << c << "'>"
      << escape(all[i].id) << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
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
