// The results (formats/results.hpp) → results.json, CSV tables and report.html (figures of thesis
// chapter 10 as inline SVG).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "percept/analysis/kind_analysis.hpp"
#include "percept/analysis/study.hpp"
#include "percept/core/errors.hpp"
#include "percept/formats/csv.hpp"
#include "percept/formats/svg.hpp"

namespace percept::analysis {
namespace {

namespace svg = formats::svg;

using nlohmann::json;
using svg::escape;
namespace res = formats::results;

// A value as the figures use it: a non-finite one (null in results.json) is missing.
double d(double v) { return std::isfinite(v) ? v : std::nan(""); }

// The line y = a + b x over [x0, x1], clipped to the y range [y0, y1].
void clipped_line(svg::Plot& p, double a, double b, double x0, double x1, double y0, double y1,
                  const std::string& color, const std::string& dash) {
  if (!std::isfinite(a) || !std::isfinite(b)) return;
  if (b != 0) {
    const double ca = (std::min(y0, y1) - a) / b, cb = (std::max(y0, y1) - a) / b;
    x0 = std::max(x0, std::min(ca, cb));
    x1 = std::min(x1, std::max(ca, cb));
  }
  if (x1 > x0) p.line(x0, a + b * x0, x1, a + b * x1, color, 1.2, dash);
}

// A number as the report prints it (the kinds' sections print theirs the same way).
std::string f(double x, int digits = 4) { return html_number(x, digits); }

// The largest finite |value| of a fitted scale and its intervals (html_scale_number's extent).
double extent_of(std::initializer_list<const std::vector<double>*> values) {
  double extent = 0;
  for (const auto* v : values)
    for (double x : *v)
      if (std::isfinite(x)) extent = std::max(extent, std::abs(x));
  return extent;
}

std::string f_p(const res::Concordance& w) {
  if (w.p == 0 && std::isfinite(w.log10_p)) return "10<sup>" + f(w.log10_p, 5) + "</sup>";
  return f(w.p);
}

// A table cell: strings through the codec with the formula guard (a person opens these files in
// a spreadsheet), numbers as JSON writes them, missing and non-finite values empty.
std::string cell(const json& v) {
  if (v.is_string()) return formats::csv::cell(v.get<std::string>(), formats::csv::Guard::formula);
  if (v.is_null()) return "";
  if (v.is_number_float() && !std::isfinite(v.get<double>())) return "";
  return v.dump();
}

class Csv {
 public:
  explicit Csv(std::vector<std::string> header) : cols_(header.size()) { row(header); }
  template <typename... T>
  void add(const T&... v) {
    std::vector<std::string> r{cell(json(v))...};
    row(r);
  }
  std::string str() const { return out_.str(); }

 private:
  void row(const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) out_ << (i ? "," : "") << cells[i];
    out_ << "\n";
  }
  std::size_t cols_;
  std::ostringstream out_;
};

std::string label_of(const res::Task& task, const std::string& id) {
  for (std::size_t i = 0; i < task.items.size(); ++i)
    if (task.items[i] == id) return task.labels[i];
  return id;
}

std::size_t index_of(const res::Task& task, const std::string& id) {
  for (std::size_t i = 0; i < task.items.size(); ++i)
    if (task.items[i] == id) return i;
  return 0;
}

// Fig. 10.2: the interval scale of thesis z-scores (labels above, rotated as in the thesis) and
// the similarity groups below it as dashed frames, one row per group.
std::string figure_scale(const res::Task& t) {
  const auto& z = t.scale->thesis.z;
  double lo = 0, hi = 0;
  for (const double v : z)
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  const auto& groups = t.scale->similarity_groups;
  const double rows = static_cast<double>(groups.size());
  const double row_px = 16, top_px = 160;
  svg::Plot p(760, top_px + 40 + row_px * (rows + 1.5), 40, 110, top_px, 40);
  p.x_range(lo - 0.15, hi + 0.15);
  p.y_range(-rows - 1, 0.5);
  p.title("Interval scale (z-scores of the mean ranks) and similarity groups");
  // The axis says which end is better in the study's words (--study), else neutrally.
  const auto& w = t.words;
  std::string axis = "z-score (higher = ranked first";
  if (w.count("first"))
    axis += ": " + w.at("first");
  else if (w.count("criterion"))
    axis += " for " + w.at("criterion");
  p.x_axis(axis + ")", true);
  p.line(lo - 0.1, 0, hi + 0.1, 0, "#333", 1.5);
  // Items closer than a label's height share one label ("a, b, c").
  std::vector<std::pair<double, std::string>> pts;
  for (std::size_t i = 0; i < z.size(); ++i)
    if (std::isfinite(z[i])) pts.emplace_back(z[i], t.labels[i]);
  std::sort(pts.begin(), pts.end());
  const double z_extent = extent_of({&z});
  for (std::size_t k = 0; k < pts.size();) {
    std::size_t e = k + 1;
    std::string label = pts[k].second;
    while (e < pts.size() && p.X(pts[e].first) - p.X(pts[k].first) < 11)
      label += ", " + pts[e++].second;
    for (std::size_t j = k; j < e; ++j)
      p.point(pts[j].first, 0, svg::color(0), 4.5,
              pts[j].second + ": z = " + html_scale_number(pts[j].first, z_extent));
    p.text(p.X(pts[k].first) + 2, p.Y(0) - 9, label, "start", 10.5, -50);
    k = e;
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    double a = 1e300, b = -1e300;
    for (const auto& id : groups[g]) {
      const double v = d(z[index_of(t, id)]);
      a = std::min(a, v);
      b = std::max(b, v);
    }
    const double y = -1.0 - static_cast<double>(g), pad = 0.025 * (hi - lo + 0.3);
    p.rect(a - pad, y - 0.35, b + pad, y + 0.35, "rgba(0,114,178,0.10)", "#0072B2", "4 3");
    const std::size_t size = groups[g].size();
    p.text(p.X(b + pad) + 4, p.Y(y) + 4, std::to_string(size) + (size == 1 ? " item" : " items"),
           "start", 9.5);
  }
  return p.str();
}

// Case V scale with bootstrap intervals, items sorted by scale, and beside each item the
// Plackett–Luce log-worth (centred at 0, as Case V is) with ±1.96 quasi-standard errors.
std::string figure_case_v(const res::Task& t) {
  const auto& cv = t.scale->case_v;
  const std::size_t n = cv.scale.size();
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](auto a, auto b) { return d(cv.scale[a]) > d(cv.scale[b]); });
  double lo = 0, hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    lo = std::min({lo, d(cv.scale[i]), cv.ci_low.empty() ? 0.0 : d(cv.ci_low[i])});
    hi = std::max({hi, d(cv.scale[i]), cv.ci_high.empty() ? 0.0 : d(cv.ci_high[i])});
  }
  const res::PlackettLuce* pl = t.scale->plackett_luce.error ? nullptr : &t.scale->plackett_luce;
  std::vector<double> pl_centred, pl_half(n, 0.0);
  if (pl) {
    double mean = 0;
    for (std::size_t i = 0; i < n; ++i) mean += d(pl->log_worth[i]) / static_cast<double>(n);
    for (std::size_t i = 0; i < n; ++i) {
      pl_centred.push_back(d(pl->log_worth[i]) - mean);
      const double q = d(pl->qse[i]);
      if (std::isfinite(q)) pl_half[i] = 1.96 * q;
      lo = std::min(lo, pl_centred[i] - pl_half[i]);
      hi = std::max(hi, pl_centred[i] + pl_half[i]);
    }
  }
  svg::Plot p(760, 60 + (pl ? 30.0 : 22.0) * static_cast<double>(n), 150, 20, pl ? 44 : 28, 40);
  p.x_range(lo - 0.2, hi + 0.2);
  p.y_range(-0.5, static_cast<double>(n) - 0.5);
  const std::size_t b = cv.bootstrap;
  p.title(b > 0 ? "Thurstone Case V (JOD, " + std::to_string(b) +
                      " bootstrap samples, 95 % intervals)"
                : std::string("Thurstone Case V (JOD; no intervals: --bootstrap 0)"));
  if (pl)
    p.subtitle(
        "dots: Case V; squares, below: Plackett–Luce log-worth with ties (centred, ±1.96 "
        "quasi-SE)");
  p.x_axis(pl ? "JOD (Case V) · log-worth (Plackett–Luce)" : "JOD (1 JOD = 75 % preference)", true);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = order[k];
    const double y = static_cast<double>(n - 1 - k) + (pl ? 0.15 : 0.0);
    if (!cv.ci_low.empty()) {
      p.line(d(cv.ci_low[i]), y, d(cv.ci_high[i]), y, "#555", 1.5);
      p.line(d(cv.ci_low[i]), y - 0.2, d(cv.ci_low[i]), y + 0.2, "#555", 1.5);
      p.line(d(cv.ci_high[i]), y - 0.2, d(cv.ci_high[i]), y + 0.2, "#555", 1.5);
    }
    p.point(d(cv.scale[i]), y, svg::color(3), 4.5);
    if (pl) {
      const double y2 = y - 0.35, x = pl_centred[i];
      if (pl_half[i] > 0) p.line(x - pl_half[i], y2, x + pl_half[i], y2, svg::color(1), 1.5);
      p.raw("<rect x=\"" + svg::num(p.X(x) - 4) + "\" y=\"" + svg::num(p.Y(y2) - 4) +
            "\" width=\"8\" height=\"8\" fill=\"" + svg::color(1) + "\"/>");
    }
    p.text(p.left() - 8, p.Y(static_cast<double>(n - 1 - k)) + 4, t.labels[i], "end", 11);
  }
  return p.str();
}

// Fig. 10.4: box plots of the ranks per item, in scale order.
std::string figure_rank_boxes(const res::Task& t) {
  const auto& order = t.scale->scale_order;
  const std::size_t n = order.size();
  svg::Plot p(760, 300, 50, 16, 28, 90);
  p.x_range_categories(n);
  p.y_range(static_cast<double>(n) + 0.5, 0.5);  // rank 1 on top
  p.title("Ranks per item (box: quartiles, type 7; whiskers: min and max)");
  p.y_axis("rank (1 = first)");
  std::vector<std::string> labels;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = index_of(t, order[k]);
    const auto& r = t.scale->item_summary[i].ranks;
    p.box(static_cast<double>(k), 0.5, d(r.min), d(r.q1), d(r.median), d(r.q3), d(r.max),
          "#cfe3f3");
    p.point(static_cast<double>(k), d(t.scale->item_summary[i].mean_rank), svg::color(3), 3,
            "mean rank");
    labels.push_back(t.labels[i]);
  }
  p.x_categories(labels, "");
  return p.str();
}

// Fig. 10.5: normal Q-Q plot of the proportions.
std::string figure_qq(const res::Task& t) {
  const auto& qq = t.scale->qq;
  svg::Plot p(370, 300, 56, 16, 44, 44);
  double lo = 1e300, hi = -1e300, ylo = 1e300, yhi = -1e300;
  for (std::size_t i = 0; i < qq.sample.size(); ++i) {
    lo = std::min(lo, d(qq.theoretical[i]));
    hi = std::max(hi, d(qq.theoretical[i]));
    ylo = std::min(ylo, d(qq.sample[i]));
    yhi = std::max(yhi, d(qq.sample[i]));
  }
  const double pad = 0.05 * (yhi - ylo + 1e-9);
  p.x_range(lo - 0.2, hi + 0.2);
  p.y_range(ylo - pad, yhi + pad);
  p.title("Normal Q-Q plot of the proportions");
  if (const auto& sw = t.scale->shapiro_proportions; sw && !sw->error)
    p.subtitle("Shapiro-Wilk W = " + f(sw->W) + ", p = " + f(sw->p) + " (H0: normal)");
  p.x_axis("theoretical normal quantiles", true);
  p.y_axis("proportion p = (n − mean rank)/(n − 1)");
  const double a = d(qq.intercept), b = d(qq.slope);
  clipped_line(p, a, b, lo - 0.2, hi + 0.2, ylo - pad, yhi + pad, "#D55E00", "5 3");
  for (std::size_t i = 0; i < qq.sample.size(); ++i)
    p.point(d(qq.theoretical[i]), d(qq.sample[i]), svg::color(0), 3.5);
  return p.str();
}

// Fig. 10.3: durations per presentation order.
std::string figure_durations(const res::Task& t) {
  const auto& durations = t.scale->durations;
  if (durations.by_position.empty()) return "";
  const auto& by = durations.by_position;
  std::vector<std::string> labels;
  double hi = 0;
  for (const auto& [pos, v] : by) {
    labels.push_back("position " + pos + " (n=" + std::to_string(v.n) + ")");
    hi = std::max(hi, d(v.seconds.max));
  }
  svg::Plot p(370, 300, 56, 16, 44, 44);
  p.x_range_categories(labels.size());
  p.y_range(0, hi * 1.05 + 1e-9);
  p.title("Ranking duration by presentation order");
  if (durations.order_test)
    p.subtitle("order effect: Mann-Whitney U = " + f(durations.order_test->U) +
               ", p = " + f(durations.order_test->p));
  p.y_axis("seconds");
  std::size_t k = 0;
  for (const auto& [pos, v] : by) {
    const auto& s = v.seconds;
    p.box(static_cast<double>(k), 0.45, d(s.min), d(s.q1), d(s.median), d(s.q3), d(s.max),
          k == 0 ? "#cfe3f3" : "#f6dcc4");
    ++k;
  }
  p.x_categories(labels, "");
  return p.str();
}

// Fig. 10.6: relative frequency of each criterion per item and overall.
std::string figure_criteria(const res::Task& t) {
  if (!t.scale->criteria) return "";
  const auto& c = *t.scale->criteria;
  const auto& names = c.names;
  const std::size_t n = t.items.size(), k = names.size();
  svg::Plot p(760, 300, 50, 130, 28, 90);
  p.x_range_categories(n + 1);
  p.y_range(0, 1);
  p.title("Criteria used (share of answers per item, in scale order, and over the task)");
  p.y_axis("relative frequency");
  std::vector<std::string> labels;
  const double w = 0.8 / static_cast<double>(std::max<std::size_t>(k, 1));
  // Items in the order of the scale (as the other figures), then the task as a whole.
  const auto& order = t.scale->scale_order;
  const auto share = [&](const std::string& id, const std::string& name) {
    if (id.empty()) return c.overall.at(name);
    const auto& v = c.per_item.at(id).at(name);
    return v ? *v : std::nan("");
  };
  for (std::size_t i = 0; i <= n; ++i) {
    const bool overall = i == n;
    const std::string id = overall ? "" : order[i];
    labels.push_back(overall ? "all items" : label_of(t, id));
    for (std::size_t j = 0; j < k; ++j) {
      const double v = d(share(id, names[j]));
      if (!std::isfinite(v)) continue;
      const double x = static_cast<double>(i) - 0.4 + w * static_cast<double>(j);
      p.rect(x, 0, x + w * 0.9, v, svg::color(j));
    }
  }
  p.x_categories(labels, "");
  p.line(static_cast<double>(n) - 0.5, 0, static_cast<double>(n) - 0.5, 1, "#777", 1, "4 3");
  for (std::size_t j = 0; j < k; ++j) {
    const double y = p.top() + 10 + 16 * static_cast<double>(j);
    p.raw("<rect x=\"" + svg::num(p.right_edge() + 12) + "\" y=\"" + svg::num(y - 9) +
          "\" width=\"10\" height=\"10\" fill=\"" + svg::color(j) + "\"/>");
    p.text(p.right_edge() + 26, y, names[j], "start", 11);
  }
  return p.str();
}

// Fig. 10.8: a metric against the z-scores (z on the x axis, as the thesis) with the
// regression line of the metric on z.
std::string figure_correlation(const res::Task& t, const res::Correlation& c) {
  svg::Plot p(370, 300, 60, 16, 44, 44);
  double lo = 1e300, hi = -1e300, ylo = 1e300, yhi = -1e300;
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    lo = std::min(lo, d(c.z[i]));
    hi = std::max(hi, d(c.z[i]));
    ylo = std::min(ylo, d(c.x[i]));
    yhi = std::max(yhi, d(c.x[i]));
  }
  const double px = 0.08 * (hi - lo + 1e-12), py = 0.08 * (yhi - ylo + 1e-12);
  p.x_range(lo - px, hi + px);
  p.y_range(ylo - py, yhi + py);
  const std::string metric = c.metric;
  p.title(metric + " against the z-scores");
  p.subtitle("Pearson r = " + f(c.r) + ", r² = " + f(c.r2) + ", p = " + f(c.p) +
             ", n = " + f(static_cast<double>(c.n)));
  p.x_axis("z-score (higher = ranked first)", true);
  p.y_axis(metric);
  clipped_line(p, d(c.metric_on_z.intercept), d(c.metric_on_z.slope), lo - px, hi + px, ylo - py,
               yhi + py, "#D55E00", "");
  for (std::size_t i = 0; i < c.x.size(); ++i)
    p.point(d(c.z[i]), d(c.x[i]), svg::color(0), 3.5,
            label_of(t, c.items[i]) + ": z = " + f(c.z[i]) + ", " + metric + " = " + f(c.x[i]));
  return p.str();
}

bool is_ace(const res::Correlation& c) {
  std::string m = c.metric;
  for (auto& ch : m) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return m == "ace" || m.rfind("ace_", 0) == 0 || m.rfind("ace-", 0) == 0;
}

// Table 10.3: Pearson's r of every metric against the z-scores, one row per task.
std::string table_10_3(const res::Document& r) {
  const std::vector<std::string>& metrics = r.metrics;
  if (metrics.empty()) return "";
  const double alpha = d(r.options.alpha);
  std::ostringstream h;
  h << "<h2>Correlation with the metrics, all tasks</h2><p class=\"note\">Pearson "
       "r of each metric with the thesis z-scores of the task (signed; the thesis lists |r|). "
       "<b>Bold</b>: p &lt; α = "
    << f(r.options.alpha) << " (two-sided, n − 2 df, uncorrected); hover a cell for p and n; "
    << "– : fewer than 3 items with a value.</p><div class=\"wide\"><table><tr><th>task</th>";
  for (const auto& m : metrics) h << "<th>" << escape(m) << "</th>";
  h << "</tr>";
  for (const auto& t : r.tasks) {
    h << "<tr><td>" << escape(t.task) << "</td>";
    for (const auto& m : metrics) {
      const res::Correlation* found = nullptr;
      if (t.scale)
        for (const auto& c : t.scale->correlations)
          if (c.metric == m) found = &c;
      if (!found) {
        h << "<td>–</td>";
        continue;
      }
      const bool sig = d(found->p) < alpha;
      h << "<td title=\"p = " << f(found->p) << ", n = " << f(static_cast<double>(found->n))
        << "\">" << (sig ? "<b>" : "") << f(found->r, 3) << (sig ? "</b>" : "") << "</td>";
    }
    h << "</tr>";
  }
  h << "</table></div>";
  return h.str();
}

// The study's word for a criterion id ("coherent_motion" → "coherent motion").
std::string words_of(const std::string& id) {
  std::string w = id;
  for (auto& c : w)
    if (c == '_') c = ' ';
  return w;
}

// What the task asked, in the study's words (--study), else the task id.
std::string criterion_of(const res::Task& t) {
  const auto w = t.words.find("criterion");
  return w != t.words.end() ? words_of(w->second) : "task " + t.task;
}

// Which end of the scale is which, in the study's words where it has them.
std::string direction_of(const res::Task& t) {
  const auto w = t.words.find("first");
  if (w != t.words.end()) return "→ ranked first: " + w->second;
  return "→ ranked first";
}

// One panel of the summary (Fig. 11.4 style): the task's items in the order of their mean ranks
// (the order the similarity groups follow), each with its Case V value and bootstrap interval in
// z units, and the groups as bars on the right spanning their members' rows.
std::string summary_panel(const res::Task& t) {
  const auto& order = t.scale->scale_order;
  const auto& cv = t.scale->case_v;
  const std::size_t n = order.size();
  const auto& groups = t.scale->similarity_groups;
  const bool ci = !cv.ci_low_z.empty();
  double lo = 0, hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    lo = std::min({lo, d(cv.scale_z[i]), ci ? d(cv.ci_low_z[i]) : 0.0});
    hi = std::max({hi, d(cv.scale_z[i]), ci ? d(cv.ci_high_z[i]) : 0.0});
  }
  const double group_px = 10, right = 12 + group_px * static_cast<double>(groups.size());
  svg::Plot p(326, 84 + 20.0 * static_cast<double>(n), 132, right, 46, 34);
  p.x_range(lo - 0.1, hi + 0.1);
  p.y_range(static_cast<double>(n) - 0.2, -0.6);  // first in the order on top
  const std::string& scene = t.scene;
  p.title(criterion_of(t) + (scene.empty() ? "" : " · " + words_of(scene)));
  p.subtitle(direction_of(t));
  p.x_axis("Case V scale (z units)", true);
  std::map<std::string, std::size_t> row;
  for (std::size_t k = 0; k < n; ++k) row[order[k]] = k;
  const double extent = extent_of({&cv.scale_z, &cv.ci_low_z, &cv.ci_high_z});
  const auto z = [extent](double v) { return html_scale_number(v, extent); };
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = index_of(t, order[k]);
    const double y = static_cast<double>(k);
    if (ci) p.line(d(cv.ci_low_z[i]), y, d(cv.ci_high_z[i]), y, "#555", 1.5);
    const std::string& label = t.labels[i];
    p.point(d(cv.scale_z[i]), y, svg::color(3), 4.5,
            label + ": " + z(cv.scale_z[i]) +
                (ci ? " (" + z(cv.ci_low_z[i]) + " … " + z(cv.ci_high_z[i]) + ")" : ""));
    p.text(p.left() - 6, p.Y(y) + 4, label, "end", 10.5);
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    std::size_t a = n, b = 0;
    for (const auto& id : groups[g]) {
      a = std::min(a, row[id]);
      b = std::max(b, row[id]);
    }
    const double x = p.right_edge() + 5 + group_px * static_cast<double>(g);
    const double y0 = p.Y(static_cast<double>(a) - 0.35), y1 = p.Y(static_cast<double>(b) + 0.35);
    p.raw("<rect x=\"" + svg::num(x) + "\" y=\"" + svg::num(y0) + "\" width=\"6\" height=\"" +
          svg::num(y1 - y0) +
          "\" rx=\"3\" fill=\"rgba(0,114,178,0.18)\" stroke=\"#0072B2\"><title>similarity group " +
          std::to_string(g + 1) + "</title></rect>");
  }
  return p.str();
}

// The summary of every task (Fig. 11.4 of the thesis): one row per criterion, one panel per
// motion (scene) in the study's task order.
std::string summary_figure(const res::Document& r) {
  std::vector<std::string> criteria;
  std::map<std::string, std::vector<const res::Task*>> panels;
  for (const auto& t : r.tasks) {
    if (!t.scale) continue;
    const std::string c = criterion_of(t);
    if (!panels.count(c)) criteria.push_back(c);
    panels[c].push_back(&t);
  }
  if (criteria.empty()) return "";
  const auto& o = r.options;
  std::ostringstream h;
  h << "<h2>Scales and similarity groups of all tasks</h2><figure class=\"summary\">";
  for (const auto& c : criteria) {
    h << "<div class=\"figs\">";
    for (const res::Task* t : panels[c]) h << summary_panel(*t);
    h << "</div>";
  }
  h << "<figcaption class=\"note\">One panel per task, a row of panels per criterion, in the "
       "study's order; the arrow names the end ranked first (higher z). Dots: Thurstone Case V "
       "scale (z units) with "
    << (o.bootstrap > 0 ? std::string("95 % bootstrap intervals")
                        : std::string("no intervals (--bootstrap 0)"))
    << "; items from the top in the order of their mean ranks. Bars on the right: similarity "
       "groups ("
    << (o.groups_test == "rank-sum" ? "Wilcoxon rank-sum" : "Wilcoxon signed-rank")
    << " test, α = " << f(o.alpha) << (o.holm ? ", Holm" : ", uncorrected")
    << "): within a bar no pair differs significantly; items without a common bar do. An item "
       "may belong to several groups.</figcaption></figure>";
  return h.str();
}

// Post-hoc power of the task (results.json post_hoc_power), labelled as what it is.
std::string power_html(const res::Task& t) {
  if (!t.scale->post_hoc_power) return "";
  const auto& p = *t.scale->post_hoc_power;
  if (p.error) return "<p class=\"note\">Post-hoc power not computed: " + escape(*p.error) + "</p>";
  std::ostringstream h;
  h << "<h3>Post-hoc power (from this study's own fit)</h3><p class=\"note\">What power this "
       "study had, estimated after the fact: "
    << p.simulations << " simulated studies of " << p.judges
    << " judges whose true scale is this task's Case V fit (and its share of ties), analysed "
       "with the same test and correction as the groups above. It is optimistic (the fitted "
       "differences are taken as true) and says how reliably the groups could be drawn, not "
       "whether a difference exists. All adjacent pairs separated in "
    << f(d(p.all_adjacent) * 100, 3)
    << " % of them. <code>percept plan</code> answers the question before a study.</p>"
       "<table><tr><th>adjacent pair (ranked first, then)</th><th>separated</th></tr>";
  for (std::size_t k = 0; k < p.pairs.size(); ++k)
    h << "<tr><td>" << escape(label_of(t, p.pairs[k][0])) << " › "
      << escape(label_of(t, p.pairs[k][1])) << "</td><td>" << f(d(p.separated[k]) * 100, 3)
      << " %</td></tr>";
  h << "</table>";
  return h.str();
}

// What was computed and how (the paragraph a paper's methods section needs).
std::string methods_html(const res::Document& r) {
  const auto& o = r.options;
  const bool rank_sum = o.groups_test == "rank-sum";
  std::ostringstream h;
  h << "<h2>Methods</h2><p class=\"methods\">Each participant's ranking is converted to "
       "mid-ranks (rank 1 = the first position; tied items share the mean of the ranks they "
       "span). <b>Concordance</b>: Kendall's W with the tie correction, tested by χ² = m(n − 1)W "
       "with n − 1 degrees of freedom (H0: no agreement), for the merged panel and per "
       "presentation position. <b>Scale</b>: z-scores of the items' proportions p = (n − mean "
       "rank)/(n − 1) "
       "(standardised with their sample standard deviation; higher = ranked first), and Thurstone "
       "Case V fitted by maximum likelihood to all pairwise preferences (a "
       "tie counts half a win each way; smooth prior of 0.5 virtual tied comparisons per pair), "
       "with 95 % percentile intervals from "
    << f(static_cast<double>(o.bootstrap)) << " bootstrap resamples of the participants (seed "
    << f(static_cast<double>(o.seed))
    << "). <b>Normality</b> of the proportions: Shapiro–Wilk (Royston's algorithm). "
       "<b>Pairwise differences</b> and similarity groups: for each of the n(n − 1)/2 pairs of "
       "items of a task, "
    << (rank_sum
            ? "the Wilcoxon rank-sum (Mann–Whitney U) test on the two items' rank columns, as in "
              "the thesis (normal approximation with the tie-corrected variance and a continuity "
              "correction; exact when both samples have at most 8 values and nothing is tied). "
              "It treats the ranks one participant gives as independent samples, which they "
              "are not: with simulated observers ranking equal items it rejected 5.9 % of "
              "the pairs among 10 items and 7.4 % among 6 at α = 0.05 (docs/analysis.md); "
              "the paired signed-rank test, which holds its level, is in "
              "<code>pairwise.csv</code> too"
            : "the Wilcoxon signed-rank test on the per-participant rank differences (paired: "
              "every participant ranked both items; zero differences are dropped; exact "
              "permutation distribution of the mid-rank sum for n ≤ 50 without zeros, else the "
              "normal approximation with the tie-corrected variance, no continuity correction); "
              "the thesis's rank-sum test is in <code>pairwise.csv</code> too")
    << ", two-sided, at α = " << f(o.alpha) << ", "
    << (o.holm ? "with Holm's step-down correction over the pairs of each task"
               : "without correction for the number of pairs (percept analyze --holm applies "
                 "Holm's step-down correction)")
    << ". A similarity group is a maximal run of consecutive items along the z-score scale with "
       "no significant pair. <b>Order effect</b>: Mann–Whitney U test of the ranking durations "
       "(client clock) between the first two presentation positions. <b>Metrics</b>: Pearson's "
       "r with its two-sided p and least-squares regression lines. Box plots: quartiles of R's "
       "type 7, whiskers at the minimum and maximum.</p>";
  return h.str();
}

std::string w_row(const std::string& name, const res::Concordance& w) {
  if (w.error)
    return "<tr><td>" + escape(name) + "</td><td>" + std::to_string(w.m) +
           "</td><td colspan=\"5\">" + escape(*w.error) + "</td></tr>";
  return "<tr><td>" + escape(name) + "</td><td>" + f(static_cast<double>(w.m)) + "</td><td>" +
         f(w.W, 3) + "</td><td>" + f(w.W_uncorrected, 3) + "</td><td>" + f(w.chi2, 5) +
         "</td><td>" + f(w.df) + "</td><td>" + f_p(w) + "</td></tr>";
}

}  // namespace

std::string render_report_html(const res::Document& r) {
  std::ostringstream h;
  std::string study;
  for (const auto& id : r.study_ids) study += (study.empty() ? "" : ", ") + id;
  h << "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\">"
       "<title>Percept analysis"
    << (study.empty() ? "" : ": " + escape(study))
    << "</title><style>"
       "body{font-family:sans-serif;max-width:1000px;margin:24px auto;color:#222;padding:0 12px}"
       "table{border-collapse:collapse;margin:8px 0 16px}td,th{border:1px solid #ccc;"
       "padding:3px 8px;text-align:right;font-size:13px}th{background:#f2f2f2}"
       "td:first-child,th:first-child{text-align:left}.figs{display:flex;flex-wrap:wrap;gap:12px}"
       "h2{border-bottom:2px solid #0072B2;padding-bottom:4px}.note{color:#555;font-size:13px}"
       ".methods{font-size:14px;line-height:1.45}.wide{overflow-x:auto}"
       ".simulated{background:#fde8e0;border:2px solid #D55E00;padding:8px 12px;font-weight:bold}"
       "details summary{cursor:pointer;color:#0072B2;margin:6px 0}"
       "figure{margin:8px 0}.summary .figs{gap:4px}"
       "</style></head><body>";
  const auto& o = r.options;
  const auto& parts = r.participants;
  // A study of a kind's tasks only (forced choices) has no ranking section, only the kind's.
  const bool rankings = !r.tasks.empty();
  h << "<h1>Percept: analysis" << (rankings ? " of the rankings" : "")
    << (study.empty() ? "" : " — " + escape(study)) << "</h1>";
  if (parts.simulated > 0)
    h << "<p class=\"simulated\">" << parts.simulated
      << " of these participants are simulated observers (recruitment parameter "
         "SIMULATED_OBSERVER): validation data, not a study.</p>";
  h << "<p class=\"note\">" << parts.included << " of " << parts.total << " participants included"
    << (o.all_participants       ? ""
        : parts.failed_catch > 0 ? " (completed only; " + std::to_string(parts.failed_catch) +
                                       " left out for a failed attention trial)"
                                 : std::string(" (completed only)"));
  if (rankings)
    h << "; " << r.tasks.size() << (r.tasks.size() == 1 ? " ranking task" : " ranking tasks")
      << ". Similarity groups: "
      << (o.groups_test == "rank-sum" ? "Wilcoxon rank-sum (as the thesis)"
                                      : "Wilcoxon signed-rank (paired)")
      << ", α = " << f(o.alpha) << (o.holm ? ", Holm-corrected" : ", uncorrected")
      << ". Tables: <code>scale.csv</code>, <code>pairwise.csv</code> (both tests), "
         "<code>kendall_w.csv</code> and the others next to this file";
  h << ".</p>";
  if (!r.external_methods.empty()) {
    h << "<p class=\"note\">External methods (frames rendered outside Percept, imported by "
         "<code>study build</code>; analysed like the others): ";
    for (std::size_t i = 0; i < r.external_methods.size(); ++i)
      h << (i ? ", " : "") << escape(r.external_methods[i].label) << " (group <code>"
        << escape(r.external_methods[i].group) << "</code>)";
    h << ".</p>";
  }
  if (rankings) h << methods_html(r);
  h << summary_figure(r);
  // Sections only for what the study collected: no empty criteria or metrics per task.
  bool any_criteria = false;
  for (const auto& t : r.tasks) any_criteria = any_criteria || (t.scale && t.scale->criteria);
  if (rankings && (!any_criteria || r.metrics.empty()))
    h << "<p class=\"note\">"
      << (any_criteria ? "" : "No criteria form was answered in this study. ")
      << (r.metrics.empty()
              ? "No metrics given (<code>percept analyze … --metrics metrics.csv</code> adds "
                "their correlation with the scale)."
              : "")
      << "</p>";
  for (const auto& t : r.tasks) {
    const std::string& task = t.task;
    h << "<h2>" << escape(criterion_of(t))
      << (t.scene.empty() ? std::string() : " · " + escape(words_of(t.scene))) << " <small>(task "
      << escape(task) << ")</small></h2><p class=\"note\">" << t.judges << " judges, "
      << t.items.size() << " items; higher z = ranked first"
      << (t.words.count("first") ? " (" + escape(t.words.at("first")) + ")" : std::string())
      << ".</p>";
    h << "<h3>Concordance</h3><table><tr><th>set</th><th>judges</th><th>W</th>"
         "<th>W (no tie corr.)</th><th>χ²</th><th>df</th><th>p</th></tr>";
    h << w_row("merged", t.kendall_w);
    for (const auto& [pos, w] : t.kendall_w_by_position)
      h << w_row("presented at position " + pos, w);
    h << "</table>";
    if (!t.scale) {
      h << "<p class=\"note\">Fewer than two items: no scale.</p>";
      continue;
    }
    const res::Scale& s = *t.scale;
    h << "<h3>Interval scale and similarity groups</h3><p class=\"note\">Dashed frames: "
         "similarity groups, the maximal runs of consecutive items (in the order of the scale) "
         "whose every pair is not significantly different ("
      << (s.pairwise.groups_test == "rank-sum" ? "rank-sum" : "signed-rank")
      << " test, α = " << f(s.pairwise.alpha) << (s.pairwise.holm ? ", Holm" : "") << ").</p>"
      << figure_scale(t);
    h << "<table><tr><th>item</th><th>mean rank</th><th>p</th><th>z</th>"
         "<th>Case V (JOD)</th><th>95 % interval</th></tr>";
    const double jod_extent = extent_of({&s.case_v.scale, &s.case_v.ci_low, &s.case_v.ci_high});
    const double z_extent = extent_of({&s.thesis.z});
    const auto jod = [jod_extent](double v) { return html_scale_number(v, jod_extent); };
    for (const auto& id : s.scale_order) {
      const std::size_t i = index_of(t, id);
      const auto& cv = s.case_v;
      h << "<tr><td>" << escape(t.labels[i]) << "</td><td>" << f(s.thesis.mean_rank[i])
        << "</td><td>" << f(s.thesis.p[i]) << "</td><td>"
        << html_scale_number(s.thesis.z[i], z_extent) << "</td><td>" << jod(cv.scale[i])
        << "</td><td>" << (cv.ci_low.empty() ? "–" : jod(cv.ci_low[i]) + " … " + jod(cv.ci_high[i]))
        << "</td></tr>";
    }
    h << "</table>" << figure_case_v(t);
    h << power_html(t);
    h << "<h3>Ranks, normality and durations</h3>" << figure_rank_boxes(t) << "<div class=\"figs\">"
      << figure_qq(t) << figure_durations(t) << "</div>";
    if (s.durations.by_position.empty())
      h << "<p class=\"note\">No durations recorded for this task.</p>";
    if (any_criteria) {
      h << "<h3>Criteria used</h3>";
      if (s.criteria)
        h << figure_criteria(t);
      else
        h << "<p class=\"note\">No criteria form was answered for the items of this task.</p>";
    }
    if (r.metrics.empty()) continue;
    h << "<h3>Correlation with the metrics</h3>";
    if (s.correlations.empty()) {
      h << "<p class=\"note\">Fewer than three items of this task have metric values.</p>";
      continue;
    }
    h << "<table><tr><th>metric</th><th>n</th><th>Pearson r</th><th>p</th>"
         "<th>r²</th><th>line: metric = a + b·z</th></tr>";
    for (const auto& c : s.correlations)
      h << "<tr><td>" << escape(c.metric) << "</td><td>" << c.n << "</td><td>" << f(c.r)
        << "</td><td>" << f(c.p) << "</td><td>" << f(c.r2) << "</td><td>"
        << "a = " + f(c.metric_on_z.intercept) + ", b = " + f(c.metric_on_z.slope) << "</td></tr>";
    h << "</table><div class=\"figs\">";
    std::size_t others = 0;
    for (const auto& c : s.correlations)
      if (is_ace(c))
        h << figure_correlation(t, c);
      else
        ++others;
    h << "</div>";
    if (others > 0) {
      h << "<details><summary>"
        << (others == 1 ? std::string("Scatter plot of the other metric")
                        : "Scatter plots of the " + std::to_string(others) + " other metrics")
        << "</summary><div class=\"figs\">";
      for (const auto& c : s.correlations)
        if (!is_ace(c)) h << figure_correlation(t, c);
      h << "</div></details>";
    }
  }
  if (rankings) h << table_10_3(r);
  // Each task kind's section (kind_analysis.hpp), where results.json has its block.
  for (const auto& hook : kind_analyses())
    if (const auto it = r.kind_blocks.find(hook.kind);
        hook.report_section && it != r.kind_blocks.end())
      h << hook.report_section(it->second, r);
  h << "</body></html>\n";
  return h.str();
}

std::vector<std::string> write_study_outputs(const res::Document& results, const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw RuntimeError("cannot create the output folder '" + dir + "': " + ec.message());
  std::vector<std::string> written;
  auto write = [&](const std::string& name, const std::string& text) {
    const auto path = (fs::path(dir) / name).string();
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out) throw RuntimeError("cannot write '" + path + "'");
    written.push_back(path);
  };
  write("results.json", res::to_json(results).dump(1) + "\n");

  Csv w({"task", "set", "judges", "W", "W_uncorrected", "chi2", "df", "p", "log10_p"});
  Csv scale({"task", "item", "label", "group", "mean_rank", "p", "z", "case_v_jod", "case_v_ci_low",
             "case_v_ci_high", "case_v_z"});
  Csv pairs({"task", "test", "a", "b", "statistic", "p", "p_adjusted", "significant", "method"});
  Csv groups({"task", "group", "items"});
  Csv freq({"task", "item", "rank", "frequency"});
  Csv dur({"task", "position", "n", "mean_s", "min", "q1", "median", "q3", "max"});
  Csv crit({"task", "item", "criterion", "share"});
  Csv cor({"task", "metric", "n", "r", "p", "slope", "intercept", "r2"});
  for (const auto& t : results.tasks) {
    const std::string& task = t.task;
    auto wrow = [&](const std::string& set, const res::Concordance& x) {
      if (x.error)
        w.add(task, set, x.m, json(), json(), json(), json(), json(), json());
      else
        w.add(task, set, x.m, x.W, x.W_uncorrected, x.chi2, x.df, x.p, x.log10_p);
    };
    wrow("merged", t.kendall_w);
    for (const auto& [pos, x] : t.kendall_w_by_position) wrow("position " + pos, x);
    if (!t.scale) continue;
    const res::Scale& s = *t.scale;
    for (std::size_t i = 0; i < t.items.size(); ++i) {
      const auto& cv = s.case_v;
      scale.add(task, t.items[i], t.labels[i], t.groups[i], s.thesis.mean_rank[i], s.thesis.p[i],
                s.thesis.z[i], cv.scale[i], cv.ci_low.empty() ? json() : json(cv.ci_low[i]),
                cv.ci_high.empty() ? json() : json(cv.ci_high[i]), cv.scale_z[i]);
      const auto& fr = s.item_summary[i].frequency;
      for (std::size_t k = 0; k < fr.size(); ++k) freq.add(task, t.items[i], k + 1, fr[k]);
    }
    for (const auto& [test, rows] : {std::pair{"rank_sum", &s.pairwise.rank_sum},
                                     std::pair{"signed_rank", &s.pairwise.signed_rank}})
      for (const auto& c : *rows)
        pairs.add(task, test, c.a, c.b, c.statistic, c.p, c.p_adjusted, c.significant, c.method);
    for (std::size_t g = 0; g < s.similarity_groups.size(); ++g) {
      std::string ids;
      for (const auto& id : s.similarity_groups[g]) {
        if (!ids.empty()) ids += ' ';
        ids += id;
      }
      groups.add(task, g + 1, ids);
    }
    for (const auto& [pos, v] : s.durations.by_position)
      dur.add(task, pos, v.n, v.mean_s, v.seconds.min, v.seconds.q1, v.seconds.median, v.seconds.q3,
              v.seconds.max);
    if (s.criteria)
      for (const auto& [item, row] : s.criteria->per_item)
        for (const auto& [name, share] : row)
          crit.add(task, item, name, share ? json(*share) : json());
    for (const auto& c : s.correlations)
      cor.add(task, c.metric, c.n, c.r, c.p, c.slope, c.intercept, c.r2);
  }
  write("kendall_w.csv", w.str());
  write("scale.csv", scale.str());
  write("pairwise.csv", pairs.str());
  write("similarity_groups.csv", groups.str());
  write("rank_frequency.csv", freq.str());
  write("durations.csv", dur.str());
  write("criteria.csv", crit.str());
  write("correlations.csv", cor.str());
  write("report.html", render_report_html(results));
  return written;
}

}  // namespace percept::analysis
